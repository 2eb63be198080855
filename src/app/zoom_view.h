// Zoom mode (paper Fig. 4b): one candidate large, orbited by mouse drag and zoomed by the wheel,
// beside its network drawn with ImGui draw lists: inputs on the top row, outputs on the bottom
// row, hidden nodes between by depth (app/network_graph.h); connection colour by the weight's
// sign, thickness by |weight|, disabled connections faint, weak ones hidden on request; hovering a
// link says in words what it does.
#pragma once

#include <string>

#include "app/actions.h"
#include "app/candidates.h"
#include "app/network_graph.h"
#include "app/probe.h"

namespace neatfx::app {

class ZoomView {
public:
    bool show_disabled = true;  ///< draw disabled connections (faint, dashed look)
    float weak_links = 0.0f;    ///< hide links weaker than this share of the strongest (0: none)
    void Draw(const iec::Session& session, const View& view, Stage& stage, Actions& act, Probe& probe);
    /// The camera goes back to the candidate's own framing on the next frame (a new candidate
    /// in the slot, or zooming in).
    void reframe() { reframe_ = true; }
    /// The zoom view's texture and its GL objects go (while the context is current).
    void release() { target_ = render::RenderTarget(); }

private:
    /// The "reset view" pose of `slot`: the box the effect fills over its life (its cell's own
    /// framing) for a view of `aspect` (width / height), so the whole effect fills the view as
    /// it fills its cell (cached by the candidate's key and the aspect).
    render::OrbitCamera home(const Candidates& candidates, int slot, float aspect);

    render::OrbitCamera camera_;  ///< orbited and zoomed by the mouse
    bool reframe_ = true;
    render::RenderTarget target_;
    struct {
        std::string key;
        float aspect = 0.0f;
        render::OrbitCamera camera;
    } home_;
    struct {
        std::string key;  ///< the candidate's key (candidates.h) the layout is of
        GraphLayout layout;
    } graph_;
};

/// Draws `effect`'s network, laid out as `g`, into the current ImGui window region of size (w, h)
/// at the cursor; links weaker than `weak_links` times the strongest are left out.
void DrawNetwork(const fx::CheckedEffect& effect, const GraphLayout& g, float w, float h, bool show_disabled,
                 float weak_links, Probe& probe);

}  // namespace neatfx::app
