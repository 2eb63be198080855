// Zoom mode (paper Fig. 4b): one candidate large, orbited by mouse drag and zoomed by the wheel,
// beside its network drawn with ImGui draw lists: inputs on the top row, outputs on the bottom
// row, hidden nodes between by depth (app/network_graph.h); connection colour by the weight's
// sign, thickness by |weight|, disabled connections faint; hovering shows a weight.
#pragma once

#include <string>

#include "app/actions.h"
#include "app/candidates.h"
#include "app/gl_target.h"
#include "app/probe.h"

namespace neatfx::app {

class ZoomView {
public:
    bool show_disabled = true;  ///< draw disabled connections (faint, dashed look)
    void Draw(const iec::Session& session, const View& view, Stage& stage, Actions& act, Probe& probe);
    /// The camera goes back to the candidate's own framing on the next frame (a new candidate
    /// in the slot, or zooming in).
    void reframe() { reframe_ = true; }
    /// The zoom view's texture and its GL objects go (while the context is current).
    void release() { target_ = GlTarget(); }

private:
    /// The "reset view" pose of `slot`: its own framing for a view of `aspect` (width / height),
    /// so the effect fills the view (cached by the candidate's key and the aspect).
    render::OrbitCamera home(const iec::Session& session, const Candidates& candidates, int slot, float aspect);

    render::OrbitCamera camera_;  ///< orbited and zoomed by the mouse
    bool reframe_ = true;
    GlTarget target_;
    struct {
        std::string key;
        float aspect = 0.0f;
        render::OrbitCamera camera;
    } home_;
};

/// Draws `effect`'s network into the current ImGui window region of size (w, h) at the cursor.
void DrawNetwork(const fx::CheckedEffect& effect, float w, float h, bool show_disabled, Probe& probe);

}  // namespace neatfx::app
