// The nine live candidates on screen: for each slot of the session's current generation a
// running fx::System, the box it fills over its life (render::effect_bounds with kCandidateSeed)
// and the texture it is rendered into. A cell's camera frames its box (or, with one camera for
// all nine, the box of the nine) for the cell's own shape, so a generation looks the same after
// undo, redo and a visit from the history, and the zoom view shows the same framing larger.
// Rebuilt only for the slots whose effect changed, all nine stepped together every frame
// through fx::step_systems on one ThreadPool (or, with GPU simulation on, generic ones on the GPU).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/input.h"
#include "fx/system.h"
#include "iec/session.h"
#include "net/thread_pool.h"
#include "render/camera.h"
#include "render/framing.h"
#include "render/gpu_system.h"
#include "render/render_target.h"
#include "render/renderer.h"

namespace neatfx::app {

/// Units between floor-grid lines for a camera at `distance`: 1, 2 or 5 times a power of ten,
/// about a sixth of the distance.
float fitted_grid_spacing(float distance);

/// The seed every candidate's System runs with, so a candidate looks the same each time.
inline constexpr uint64_t kCandidateSeed = 1;
/// Simulated seconds a rebuilt candidate is run ahead, so it appears already flowing.
inline constexpr double kWarmupSeconds = 1.0;

/// `effect` as a grid cell starts it: seeded with kCandidateSeed and run kWarmupSeconds ahead.
fx::System warmed_system(const fx::CheckedEffect& effect);

struct CandidateView {
    std::optional<fx::System> system;  ///< empty when the effect cannot run (error says why)
    std::optional<render::GpuSystem> gpu;  ///< with GPU simulation on, a generic effect's: stepped and drawn instead
    std::string gpu_key;               ///< the key `gpu` was made for
    std::string gpu_error;             ///< why the GPU cannot run it ("" when it does or was not asked)
    double gpu_clock = 0.0;            ///< seconds of frame time the GPU simulation should have reached
    std::string error;
    std::string key;                   ///< the effect's JSON text: rebuilt when it changes
    std::string look;                  ///< its look in words (words.h, look_words): the caption
    render::Bounds own;                ///< the box the effect fills over its life
    render::Bounds framed;             ///< the box the cell frames (own, or the nine's)
    render::OrbitCamera camera;        ///< what the cell was last drawn with: `framed` for its shape
    render::RenderTarget target;       ///< its cell's texture
};

class Candidates {
public:
    explicit Candidates(net::ThreadPool& pool) : pool_(&pool) {}

    /// Rebuilds the slots whose effect differs from `session`'s current candidates (the nine in
    /// parallel on the pool: construct, warm up, auto-frame). Returns how many were rebuilt.
    int sync(const iec::Session& session);
    /// What every cell frames: its own box, or the box of all nine, so they are framed alike.
    void apply_framing(bool shared);
    /// With `on`, each generic candidate of `session` (which sync saw last) also gets a render::GpuSystem (made here, on the GL
    /// thread, warmed up like the System), which is stepped and drawn instead of its System;
    /// off, they are dropped. A slot the GPU cannot run keeps its System and says why in gpu_error.
    void use_gpu(const iec::Session& session, bool on);
    /// Steps every live system by `dt` seconds of frame time (one step_systems call).
    void step(double dt);
    /// One internal step of each system (the Step button).
    void step_fixed();
    /// Every system back to time 0 (same seed).
    void restart();
    /// Renders slot `slot` into its texture at `width` x `height` pixels over `background`;
    /// returns the texture name (0 if none). The camera passed overrides the slot's framing.
    unsigned render(int slot, int width, int height, const glm::vec4& background,
                    const render::RenderStyle& style, render::Renderer& renderer, render::RenderTarget* into = nullptr,
                    const render::OrbitCamera* camera = nullptr);

    CandidateView& operator[](int slot) { return views_[static_cast<size_t>(slot)]; }
    const CandidateView& operator[](int slot) const { return views_[static_cast<size_t>(slot)]; }
    /// Total live particles (owners) over the nine simulated on the processor.
    size_t particle_count() const;
    /// How many of the nine are simulated on the GPU (their particles are not counted: no read-back).
    int gpu_count() const;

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
