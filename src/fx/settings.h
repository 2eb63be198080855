// The settings of an effect: what a designer tunes besides the genome, what the effect file stores
// next to it. Every field has a default (the paper's behaviour where the paper has one), a unit and
// a range; validate_settings names the first field out of range, clamp_settings pulls every field
// into range. Distances are in world units (the editor shows a cell about 10 units across), times
// in seconds, speeds in units per second.
//
// The options block (extra network inputs and outputs) is beyond the paper and off by default.
// Turning an option on changes the network layout (fx/layout.h), so a genome evolved without it
// no longer fits: the options are part of what an effect was evolved with.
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

inline constexpr int kEffectClassCount = 4;
inline constexpr int kShapeCount = 8;
inline constexpr int kBlendModeCount = 2;

struct EffectSettings {
    // --- emission (generic, trail: particles; plane: quads; beam ignores these but ttl) ---
    uint32_t max_particles = 2000;  ///< live cap; plane: quads (4 corners each). 1..4,000,000
    float emission_rate = 300.0f;   ///< particles per second, fractions accumulate. 0..1e7
    uint32_t burst_count = 0;       ///< extra particles at start (and every burst_interval). 0..4e6
    float burst_interval = 0.0f;    ///< seconds between bursts; 0 = one burst at start. 0..3600
    float ttl_min = 1.5f;           ///< time to live, seconds, drawn uniformly in [min, max]. 0.01..3600
    float ttl_max = 2.5f;           ///< seconds, >= ttl_min. 0.01..3600
    Shape shape = Shape::Sphere;    ///< generation shape
    Vec3 shape_size = {0.3f, 0.3f, 0.3f};  ///< units, per shape (fx/shapes.h). each 0..1000

    // --- motion (paper III-C: P_t = P_{t-1} + S*V*T) ---
    float speed_scale = 1.0f;  ///< S, dimensionless. 0..100
    float max_speed = 2.0f;    ///< units/s: velocity = max_speed * tanh(network output). 0..1000

    // --- look (renderer) ---
    float particle_size = 0.3f;   ///< billboard width, units (beam: ribbon width). 0..100
    BlendMode blend = BlendMode::Additive;
    std::string texture;          ///< image path relative to the effect file; "" = built-in disc

    // --- beam (paper: the target sits at a fixed offset from the system) ---
    Vec3 beam_target = {4.0f, 0.0f, 0.0f};  ///< target offset from the system, units. each +-1000
    uint32_t beams_per_system = 3;          ///< beams alive at once. 1..1,000,000
    uint32_t control_points = 6;            ///< Bezier control points per beam. 2..32
    bool beam_pin_ends = false;  ///< option: first/last control point stay at system/target

    // --- plane ---
    float quad_size = 0.4f;   ///< side of the square a quad starts as (xz plane), units. 0.001..100
    float rise_speed = 0.5f;  ///< fixed y velocity of every corner, units/s. -100..100

    // --- trail ---
    uint32_t trail_length = 16;    ///< trail points per particle (ring buffer capacity). 1..256
    float trail_interval = 0.05f;  ///< seconds between drops (at most one per internal step). 0.001..10
    float trail_size = 0.5f;       ///< trail point size at drop, fraction of particle_size. 0..10

    // --- options beyond the paper: extra network inputs / outputs (all off = the paper) ---
    bool input_age = false;     ///< input "Age": age / time to live, 0..1
    bool input_random = false;  ///< input "Rnd": a per-particle constant uniform in [-1, 1]
    bool input_time = false;    ///< input "T": seconds since the system started
    bool output_size = false;   ///< output "Size": size = particle_size * (1 + f(o)), 0..2x
    bool output_alpha = false;  ///< output "A": alpha = (1 + f(o)) / 2 (else alpha is 1)

    friend bool operator==(const EffectSettings&, const EffectSettings&) = default;
};

/// Largest number of trail points one system may hold (max_particles * trail_length).
inline constexpr uint64_t kMaxTrailPoints = uint64_t{1} << 24;
/// Largest number of beam control points one system may hold (beams * control_points).
inline constexpr uint64_t kMaxBeamPoints = uint64_t{1} << 23;

/// The defaults of `cls` (the same for every class today; beam- and plane-only fields are
/// ignored by the other classes).
EffectSettings default_settings(EffectClass cls);

/// Empty when every field is in range, else "field_name: what is wrong" for the first bad field
/// (names as in the effect file: "ttl_max", "shape_size.y", ...). NaN is always out of range.
std::string validate_settings(const EffectSettings& s);

/// Every field pulled into its range (NaN becomes the default; ttl_max raised to ttl_min).
/// validate_settings(clamp_settings(s)) is empty except for an over-long texture path.
EffectSettings clamp_settings(EffectSettings s);

/// Stable lower-case names for files and the UI ("generic", "sphere_surface", "additive", ...).
std::string_view class_name(EffectClass c);
std::string_view shape_name(Shape s);
std::string_view blend_name(BlendMode b);

/// Inverses of the names; nullopt for an unknown name.
std::optional<EffectClass> class_from_name(std::string_view name);
std::optional<Shape> shape_from_name(std::string_view name);
std::optional<BlendMode> blend_from_name(std::string_view name);

}  // namespace neatfx::fx
