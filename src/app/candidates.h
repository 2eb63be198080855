// The nine live candidates on screen: for each slot of the session's current generation a
// running fx::System, its framing and the texture it is rendered into. The framing is a pure
// function of the effect (render::auto_frame of it and kCandidateSeed), or with one camera for
// all nine of the generation's nine, so a generation looks the same after undo, redo and a
// visit from the history. Rebuilt only for the slots whose effect changed, all nine stepped
// together every frame through fx::step_systems on one ThreadPool.
#pragma once

#include <array>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/gl_target.h"
#include "app/input.h"
#include "fx/system.h"
#include "iec/session.h"
#include "net/thread_pool.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace neatfx::app {

/// Field of view of every candidate camera, degrees.
inline constexpr float kFov = 45.0f;

/// One camera that shows every one of `cameras` (all with the same fov, yaw and pitch): their
/// centres' mean, far enough back for the farthest.
render::OrbitCamera shared_framing(std::span<const render::OrbitCamera> cameras);

/// Units between floor-grid lines for a camera at `distance`: 1, 2 or 5 times a power of ten,
/// about a sixth of the distance.
float fitted_grid_spacing(float distance);

/// The seed every candidate's System runs with, so a candidate looks the same each time.
inline constexpr uint64_t kCandidateSeed = 1;
/// Simulated seconds a rebuilt candidate is run ahead, so it appears already flowing.
inline constexpr double kWarmupSeconds = 1.0;
/// Width / height the auto-framing plans for (a grid cell is about this shape).
inline constexpr float kCellAspect = 1.5f;

/// `effect` as a grid cell starts it: seeded with kCandidateSeed and run kWarmupSeconds ahead.
fx::System warmed_system(const fx::CheckedEffect& effect);

struct CandidateView {
    std::optional<fx::System> system;  ///< empty when the effect cannot run (error says why)
    std::string error;
    std::string key;                   ///< the effect's JSON text: rebuilt when it changes
    std::string look;                  ///< its look in words (words.h, look_words): the caption
    render::OrbitCamera own;           ///< the effect's own auto-framed pose
    render::OrbitCamera camera;        ///< what the cell is drawn with (own, or the shared one)
    GlTarget target;                   ///< its cell's texture
};

class Candidates {
public:
    explicit Candidates(net::ThreadPool& pool) : pool_(&pool) {}

    /// Rebuilds the slots whose effect differs from `session`'s current candidates (the nine in
    /// parallel on the pool: construct, warm up, auto-frame). Returns how many were rebuilt.
    int sync(const iec::Session& session);
    /// Every cell's camera: its own framing, or one camera that frames all nine alike.
    void apply_framing(bool shared);
    /// Steps every live system by `dt` seconds of frame time (one step_systems call).
    void step(double dt);
    /// One internal step of each system (the Step button).
    void step_fixed();
    /// Every system back to time 0 (same seed).
    void restart();
    /// Renders slot `slot` into its texture at `width` x `height` pixels over `background`;
    /// returns the texture name (0 if none). The camera passed overrides the slot's own.
    unsigned render(int slot, int width, int height, const glm::vec4& background,
                    const render::RenderStyle& style, render::Renderer& renderer, GlTarget* into = nullptr,
                    const render::OrbitCamera* camera = nullptr);

    CandidateView& operator[](int slot) { return views_[static_cast<size_t>(slot)]; }
    const CandidateView& operator[](int slot) const { return views_[static_cast<size_t>(slot)]; }
    /// Total live particles (owners) over the nine.
    size_t particle_count() const;

private:
    net::ThreadPool* pool_;
    std::array<CandidateView, iec::kCandidates> views_;
};

/// What the grid and the zoom view draw with: the live candidates, the renderer and this
/// frame's mouse presses.
struct Stage {
    Candidates& candidates;
    render::Renderer& renderer;
    std::vector<Click>& clicks;
};

}  // namespace neatfx::app
