// The editor's look: a dark theme that lets the glowing effects carry the colour, DejaVu Sans
// when installed (fonts-dejavu-core; else ImGui's built-in font), and the colours panels share.
#pragma once

#include <imgui.h>

#include "app/probe.h"

namespace neatfx::app {

inline const ImVec4 kColourError{1.0f, 0.45f, 0.4f, 1.0f};
inline const ImVec4 kColourInfo{0.55f, 0.85f, 1.0f, 1.0f};
inline const ImVec4 kColourAccent{1.0f, 0.72f, 0.25f, 1.0f};   ///< selection
inline const ImVec4 kColourCaption{0.75f, 0.78f, 0.85f, 1.0f};
inline const ImVec4 kColourActivation{0.55f, 0.9f, 0.75f, 1.0f};

inline const ImVec4 kColourStar{1.0f, 0.82f, 0.2f, 1.0f};

/// A five-pointed star of outer radius `r` at `centre`, filled or outlined.
void draw_star(ImDrawList* dl, ImVec2 centre, float r, ImU32 colour, bool filled);

/// Colours, rounding and fonts (call once, after ImGui::CreateContext).
void apply_style();

/// The bold font for headings (the default font when no bold one was found).
ImFont* bold_font();

/// The last ImGui item's rectangle, window pixels (for the test probe).
Rect last_item_rect();

}  // namespace neatfx::app
