// Zoom mode (paper Fig. 4b): one candidate large, orbited by mouse drag and zoomed by the wheel,
// beside its network drawn with ImGui draw lists: inputs on the top row, outputs on the bottom
// row, hidden nodes between by depth (app/network_graph.h); connection colour by the weight's
// sign, thickness by |weight|, disabled connections faint; hovering shows a weight.
#pragma once

namespace neatfx::app {

class App;

struct ZoomView {
    bool show_disabled = true;  ///< draw disabled connections (faint, dashed look)
    void Draw(App& app);
};

/// Draws `slot`'s network into the current ImGui window region of size (w, h) at the cursor.
void DrawNetwork(App& app, int slot, float w, float h, bool show_disabled);

}  // namespace neatfx::app
