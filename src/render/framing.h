// How a view frames an effect by itself: the box the effect fills over its whole life (a thinned
// headless run sampled over one loop, not one instant) and the orbit pose that shows that box
// whole in a view of any shape. `neatfx render`, the editor's grid cells and zoom view and the
// Godot preview all frame through these (docs/architecture.md, "Framing").
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "fx/effect.h"
#include "render/camera.h"

namespace neatfx::render {

/// The shortest and longest simulated seconds the framing run covers.
inline constexpr double kMinFramingSeconds = 3.0;
inline constexpr double kMaxFramingSeconds = 16.0;
/// Seconds between two snapshots of the framing run.
inline constexpr double kFramingInterval = 0.1;
/// The framing run is thinned to at most this many live elements (evo::thinned_effect).
inline constexpr uint32_t kFramingElements = 4000;

/// An axis-aligned box, world units (the system at the origin).
struct Bounds {
    glm::vec3 lo{0.0f};
    glm::vec3 hi{0.0f};
};

/// The seconds of an effect's life the framing run covers: the longest life (by then every age
/// is on screen) plus one cycle, the loop period when the network sees looping time, else
/// (time since the start, or no time input) the longest life again; at least one burst interval
/// of repeating bursts; within kMinFramingSeconds..kMaxFramingSeconds.
double framing_seconds(const fx::EffectSettings& s);

/// Where `effect` (run with `seed`) is over framing_seconds: the union, over a snapshot every
/// kFramingInterval, of the box between the 2nd and 98th percentile of the elements on each axis
/// (beam: of the control points, whose hull holds the curves), so a few strays do not shrink the
/// view while nothing the effect does for long is left out; grown by half the largest particle.
Bounds effect_bounds(const fx::CheckedEffect& effect, uint64_t seed);

/// The box holding every one of `boxes` (an empty span: the empty box at the origin).
Bounds bounds_union(std::span<const Bounds> boxes);

/// The orbit pose (yaw 30, pitch 20, `fov_deg` vertical) looking at the centre of `box` from the
/// nearest distance at which all eight corners project inside 90% of a view of width / height
/// `aspect`, perspective included; at least 1 unit.
OrbitCamera frame_bounds(const Bounds& box, float fov_deg, float aspect);

/// frame_bounds(effect_bounds(effect, seed), fov_deg, aspect).
OrbitCamera auto_frame(const fx::CheckedEffect& effect, uint64_t seed, float fov_deg, float aspect = 1.0f);

/// The view of `effect`: `pose` aimed at its view centre (fx::view_centre) with `fov_deg`, or
/// without a pose auto_frame's.
OrbitCamera view_camera(const fx::CheckedEffect& effect, const std::optional<CameraPose>& pose, uint64_t seed,
                        float fov_deg, float aspect);

}  // namespace neatfx::render
