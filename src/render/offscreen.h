// One effect rendered offscreen frame by frame: a System, a RenderTarget and the camera, on a
// shared Renderer. Frame time t means round(t * 60) steps; without a camera the view is
// auto-framed once over the effect's life (render/framing.h), so every export shows one framing
// (docs/architecture.md, "Rendering").
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "fx/effect.h"
#include "fx/system.h"
#include "render/camera.h"
#include "render/gpu_system.h"
#include "render/image.h"
#include "render/render_target.h"
#include "render/renderer.h"

namespace neatfx::render {

struct FrameOptions {
    int width = 512;   ///< pixels
    int height = 512;  ///< pixels
    int samples = 4;   ///< MSAA samples (0 = none)
    uint64_t seed = 1;  ///< the System's seed
    std::optional<CameraPose> camera;  ///< nullopt: auto-framed (render/framing.h: auto_frame)
    float fov_deg = kDefaultFovDeg;    ///< vertical field of view, degrees
    glm::vec4 background{0.02f, 0.02f, 0.035f, 1.0f};  ///< rgb 0..1, alpha (0 = transparent)
    RenderStyle style;
    /// Simulate on the GPU (render/gpu_system.h: generic effects, OpenGL 4.3) and draw from its
    /// buffer; the seed's low 32 bits seed its spawn draws, which differ from the CPU's.
    bool gpu = false;
};

/// Internal steps for frame time `seconds` (negative or NaN: 0).
uint64_t steps_for_time(double seconds);

class OffscreenEffect {
public:
    /// Builds the system and the target (needs a current context; `renderer` must outlive
    /// this). nullopt with *error when the target or the GPU simulation cannot be made.
    static std::optional<OffscreenEffect> create(const fx::CheckedEffect& effect,
                                                 const FrameOptions& options, Renderer& renderer,
                                                 std::string* error = nullptr);

    /// Advances (or rebuilds and advances) the system to frame time `seconds`.
    void advance_to(double seconds);
    /// advance_to(seconds), draws and reads back: RGBA8, top row first, premultiplied colour
    /// over the background (for a transparent background: premultiplied, see unpremultiply).
    Image frame_at(double seconds);

    const OrbitCamera& camera() const { return camera_; }
    /// Draws from now on with `camera` (a whole pose, target included).
    void set_camera(const OrbitCamera& camera) { camera_ = camera; }
    const FrameOptions& options() const { return options_; }

private:
    OffscreenEffect(const fx::CheckedEffect& effect, const FrameOptions& options, Renderer& renderer,
                    RenderTarget target);
    /// A new simulation at time 0: fx::System, or with options_.gpu a GpuSystem; false with *error.
    bool restart(std::string* error);

    fx::CheckedEffect effect_;
    FrameOptions options_;
    Renderer* renderer_;
    RenderTarget target_;
    std::optional<fx::System> system_;  ///< the simulation, unless options_.gpu
    std::optional<GpuSystem> gpu_;      ///< the simulation with options_.gpu
    OrbitCamera camera_;
};

}  // namespace neatfx::render
