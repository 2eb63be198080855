// The image descriptor of a clip: its frames at kSide x kSide, the background removed by the
// per-pixel median over the frames, then features of the foreground (coverage, brightness,
// centroid and spread over time, colour, motion, a coarse occupancy map). A candidate effect gets
// the same descriptor from frames made by a CPU splat of its projected elements (no GL), with the
// camera the clip was made with, or the one `neatfx render` frames it with (docs/architecture.md,
// "Clip targets").
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "clip/clip.h"
#include "fx/effect.h"
#include "render/camera.h"

namespace neatfx::clip {

inline constexpr int kSide = 32;  ///< pixels on a side of the descriptor's frames

/// Frames at kSide x kSide, linear rgb (0.. about 1) per pixel, frame after frame.
struct Frames {
    int count = 0;
    double fps = 30.0;        ///< frames per second
    std::vector<float> rgb;   ///< count * kSide * kSide * 3
};

/// A clip's frames box-filtered to kSide x kSide (the whole frame, whatever its aspect),
/// straight alpha composed over black. fps: the clip's, or `default_fps` when it gives none.
Frames downsample(const Clip& clip, double default_fps = 30.0);

/// How a candidate is splatted: the frames of `neatfx render --frames N --fps F --warmup W`.
struct SplatOptions {
    int frames = 60;
    double fps = 30.0;
    double warmup = 3.0;   ///< seconds simulated before frame 0
    uint64_t seed = 1;     ///< the System's seed (and the auto-framing probe's)
    float aspect = 1.0f;   ///< width / height of the clip it is compared with
    float fov_deg = render::kDefaultFovDeg;
    std::optional<render::CameraPose> camera;  ///< the clip's camera; nullopt: auto-framed, as neatfx render
};

/// The effect's frames: each element (particles and their trails, beam curves, plane quads)
/// projected with render::view_camera's camera and splatted additively at kSide x kSide, its
/// colour times alpha times its projected area, then tone-mapped as the renderer does.
Frames splat(const fx::CheckedEffect& effect, const SplatOptions& options);

/// The descriptor of `frames` (a fixed length whatever the frame count; at least one frame).
std::vector<double> describe(const Frames& frames);

/// The weighted distance between two descriptors (0 for equal ones).
double descriptor_distance(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace neatfx::clip
