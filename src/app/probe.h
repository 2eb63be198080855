// The test probe (--test-capture): panels register what they drew this frame by id, a path of
// names and indices joined by '/' ("cell_images/4", "fields/ttl_max", "export_dialog/gif"), and
// values they show ("hint"); json() nests them for the editor's state.json (README, "The editor").
// Pure: no ImGui, no GL.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace neatfx::app {

/// A rectangle in window pixels.
struct Rect {
    float x = 0, y = 0, w = 0, h = 0;
};

class Probe {
public:
    /// Forgets the last frame's rectangles and values (call before the panels draw).
    void begin_frame();
    /// Where `id` was drawn this frame.
    void rect(std::string_view id, Rect r);
    /// A value `id` shows this frame.
    void value(std::string_view id, nlohmann::json v);
    /// The last rectangle registered as `id` this frame, if any.
    const Rect* find(std::string_view id) const;
    /// Everything registered, nested at '/': a part of digits is an array index (missing entries
    /// null), any other part an object key; a rectangle is [x, y, w, h].
    nlohmann::json json() const;

private:
    std::map<std::string, nlohmann::json, std::less<>> entries_;
    std::map<std::string, Rect, std::less<>> rects_;
};

}  // namespace neatfx::app
