// A number a designer can drag or type into: dragging changes it; a click or double-click
// without dragging turns it into a text field with the number selected, so typing replaces it;
// Enter or clicking elsewhere commits, Esc cancels. A typed number out of range is clamped and
// the result says so, in words, for the panel to show next to the field.
#pragma once

#include <string>

#include <imgui.h>

namespace neatfx::app {

/// Which field is being typed into (one at a time); the settings panel owns it.
struct NumberTyping {
    ImGuiID id = 0;            ///< the field in text mode, 0 when none
    bool focus = false;        ///< give it the keyboard on its next frame
    bool seen_active = false;  ///< it has had the keyboard
    int frames = 0;            ///< frames since text mode began
    double started = 0.0;      ///< ImGui time text mode began
    bool typed = false;        ///< the text differs from the number it started with
    char text[64] = "";
    char initial[64] = "";
    ImGuiID press_id = 0;      ///< the drag field pressed last
    bool press_moved = false;  ///< and whether that press dragged
    /// A field is about to take the keyboard (shortcuts must not fire meanwhile).
    bool pending() const { return id != 0 && !seen_active; }
};

struct NumberResult {
    bool changed = false;  ///< the value changed this frame (dragging or a typed commit)
    bool done = false;     ///< an edit is complete: a drag released, a typed number committed
    std::string note;      ///< why a typed number was changed ("at most 4000000"), or ""
};

/// The field `label` for `value` in [lo, hi], dragged at `speed` per pixel, shown with
/// `format` ("%.2f s"); `integer` rounds.
NumberResult number_field(NumberTyping& t, const char* label, double& value, double lo, double hi, double speed,
                          const char* format, bool integer);

/// The number at the start of `text` ("2.5", " 3 s", "1e3"); false when there is none.
bool parse_number(const char* text, double* out);

}  // namespace neatfx::app
