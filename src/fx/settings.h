// The settings of an effect: what a designer tunes besides the genome, what the effect file stores
// next to it. Every field's unit, range, default per class, label and gene behaviour are in ONE
// table, fx/settings_schema.h; validation, clamping, the file format, the editor's panel and
// `neatfx info` all read it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fx/vec3.h"

namespace neatfx::fx {

/// The four particle-system classes of the paper (section III-A, Fig. 2).
enum class EffectClass : uint8_t { Generic, Beam, Plane, Trail };

/// Generation shapes: where particles (beam control points: their jitter) spawn, relative to the
/// system position. Sizes come from EffectSettings::shape_size (see fx/shapes.h).
enum class Shape : uint8_t { Point, Sphere, SphereSurface, Box, Disk, Ring, Line, Cone };

/// How the renderer blends particles: additive (the paper's look, the default) or alpha.
enum class BlendMode : uint8_t { Additive, Alpha };

/// The curve a beam draws through its control points: the paper's one Bezier curve (smooth), a
/// Catmull-Rom spline through every point (it bends where they do), or straight segments
/// (jagged, lightning).
enum class BeamCurve : uint8_t { Bezier, Spline, Polyline };

/// What the network's velocity outputs mean (fx/layout.h): x, y and z (the paper's); out from,
/// along and around an axis (vertical; a beam's runs to its target); or out from the centre.
enum class VelocityFrame : uint8_t { Cartesian, Cylinder, Sphere };

/// What the network's time input T is (fx/layout.h, time_input): a loop phase that repeats every
/// loop_period seconds, so the effect never drifts and a game can loop it (new effects), or the
/// seconds since the system started, unbounded (files of format 2 and older).
enum class TimeMode : uint8_t { Loop, SinceStart };

inline constexpr int kEffectClassCount = 4;
inline constexpr int kShapeCount = 8;
inline constexpr int kBlendModeCount = 2;
inline constexpr int kBeamCurveCount = 3;
inline constexpr int kVelocityFrameCount = 3;
inline constexpr int kTimeModeCount = 2;

/// Plain data; the ranges and defaults live in the schema (fx/settings_schema.h). Value-initialised
/// it is NOT a valid effect: start from default_settings(cls).
struct EffectSettings {
    // --- emission (generic, trail: particles; plane: quads; beam: control-point lives) ---
    uint32_t max_particles = 0;  ///< live cap; plane: quads (4 corners each)
    float emission_rate = 0;     ///< particles per second, fractions accumulate
    uint32_t burst_count = 0;    ///< extra particles at start (and every burst_interval)
    float burst_interval = 0;    ///< seconds between bursts; 0 = one burst at start
    float ttl_min = 0;           ///< time to live, seconds, drawn uniformly in [min, max]
    float ttl_max = 0;           ///< seconds, >= ttl_min
    Shape shape = Shape::Point;  ///< generation shape
    Vec3 shape_size;             ///< units, per shape (fx/shapes.h)

    // --- motion (paper III-C: P_t = P_{t-1} + S*V*T) ---
    float speed_scale = 0;  ///< S, dimensionless
    float max_speed = 0;    ///< units/s: velocity = max_speed * tanh(network output)
    float gravity = 0;      ///< units/s^2: V.y -= gravity * age (negative: rises faster with age)
    VelocityFrame velocity_frame = VelocityFrame::Cartesian;  ///< what the velocity outputs mean

    // --- life (fx applies them, so read-back, exports and engines all see them) ---
    float fade_in = 0;      ///< share of the life over which opacity rises from 0 (smoothstep)
    float fade_out = 0;     ///< share of the life at its end over which opacity falls to 0
    float size_start = 0;   ///< size at birth, times particle_size
    float size_end = 0;     ///< size at death, times particle_size (linear over the life)

    // --- look (renderer) ---
    float particle_size = 0;  ///< billboard width, units (beam: ribbon width)
    BlendMode blend = BlendMode::Additive;
    std::string texture;      ///< image path relative to the effect file; "" = built-in glow

    // --- beam (paper: the target sits at a fixed offset from the system) ---
    Vec3 beam_target;               ///< target offset from the system, units
    uint32_t beams_per_system = 0;  ///< beams alive at once
    uint32_t control_points = 0;    ///< Bezier control points per beam
    bool beam_pin_ends = false;     ///< first/last control point stay at system/target
    BeamCurve beam_curve = BeamCurve::Bezier;  ///< the curve through the control points

    // --- plane ---
    float quad_size = 0;   ///< side of the square a quad starts as (xz plane), units
    float rise_speed = 0;  ///< fixed y velocity of every corner, units/s

    // --- trail ---
    uint32_t trail_length = 0;  ///< trail points per particle (ring buffer capacity)
    float trail_interval = 0;   ///< seconds between drops (at most one per internal step)
    float trail_size = 0;       ///< trail point size at drop, fraction of particle_size

    // --- extra network inputs / outputs beyond the paper (fx/layout.h) ---
    bool input_age = false;     ///< input "Age": age / time to live, 0..1
    bool input_random = false;  ///< input "Rnd": a per-particle constant uniform in [-1, 1]
    bool input_time = false;    ///< input "T": the time (time_input in fx/layout.h)
    TimeMode time_mode = TimeMode::Loop;  ///< what T is: a loop phase, or seconds since the start
    float loop_period = 0;      ///< seconds after which T repeats (TimeMode::Loop)
    bool output_size = false;   ///< output "Size": size = particle_size * (1 + f(o)), 0..2x
    bool output_alpha = false;  ///< output "A": alpha = (1 + f(o)) / 2 (else alpha is 1)
    bool output_rise = false;   ///< plane output "Vy": each corner's own rise on top of rise_speed

    friend bool operator==(const EffectSettings&, const EffectSettings&) = default;
};

/// Largest number of trail points one system may hold (max_particles * trail_length).
inline constexpr uint64_t kMaxTrailPoints = uint64_t{1} << 24;
/// Largest number of beam control points one system may hold (beams * control_points).
inline constexpr uint64_t kMaxBeamPoints = uint64_t{1} << 23;

/// The defaults of `cls` (the schema's default column for that class).
EffectSettings default_settings(EffectClass cls);

/// Empty when every field is in range, else "field_name: what is wrong" for the first bad field
/// (names as in the effect file: "ttl_max", "shape_size.y", ...). NaN is always out of range.
std::string validate_settings(const EffectSettings& s);

/// Every field pulled into its range (NaN becomes the default of `cls`; ttl_max raised to
/// ttl_min; counts whose product is capped reduced). validate_settings(clamp_settings(s)) is
/// empty except for an over-long texture path.
EffectSettings clamp_settings(EffectSettings s, EffectClass cls = EffectClass::Generic);

/// Stable lower-case names for files and the UI ("generic", "sphere_surface", "additive", ...).
std::string_view class_name(EffectClass c);
std::string_view shape_name(Shape s);
std::string_view blend_name(BlendMode b);
std::string_view beam_curve_name(BeamCurve c);

/// Inverses of the names; nullopt for an unknown name.
std::optional<EffectClass> class_from_name(std::string_view name);
std::optional<Shape> shape_from_name(std::string_view name);
std::optional<BlendMode> blend_from_name(std::string_view name);
std::optional<BeamCurve> beam_curve_from_name(std::string_view name);

}  // namespace neatfx::fx
