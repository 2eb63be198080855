// The settings table (fx/settings_schema.h). Columns per row, in order: key, type, unit, range,
// defaults {generic, beam, plane, trail}, group, classes, UI step and format, label, tooltip,
// gene, access.
#include "fx/settings_schema.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace neatfx::fx {

namespace {

using S = EffectSettings;
using F = FieldType;
using G = Group;

constexpr std::array<std::string_view, kShapeCount> kShapeNames = {
    "point", "sphere", "sphere_surface", "box", "disk", "ring", "line", "cone"};
constexpr std::array<std::string_view, kBlendModeCount> kBlendNames = {"additive", "alpha"};
constexpr std::array<std::string_view, kBeamCurveCount> kBeamCurveNames = {"bezier", "spline", "polyline"};
constexpr std::array<std::string_view, kVelocityFrameCount> kFrameNames = {"cartesian", "cylinder", "sphere"};
constexpr std::array<std::string_view, kTimeModeCount> kTimeModeNames = {"loop", "since_start"};

constexpr uint8_t kEmitters = class_bit(EffectClass::Generic) | class_bit(EffectClass::Plane) |
                              class_bit(EffectClass::Trail);
constexpr uint8_t kBeam = class_bit(EffectClass::Beam);
constexpr uint8_t kPlane = class_bit(EffectClass::Plane);
constexpr uint8_t kTrail = class_bit(EffectClass::Trail);
constexpr std::array<double, 4> all(double v) { return {v, v, v, v}; }

int get_shape(const S& s) { return static_cast<int>(s.shape); }
void set_shape(S& s, int v) { s.shape = static_cast<Shape>(v); }
int get_blend(const S& s) { return static_cast<int>(s.blend); }
void set_blend(S& s, int v) { s.blend = static_cast<BlendMode>(v); }
int get_frame(const S& s) { return static_cast<int>(s.velocity_frame); }
void set_frame(S& s, int v) { s.velocity_frame = static_cast<VelocityFrame>(v); }
int get_time_mode(const S& s) { return static_cast<int>(s.time_mode); }
void set_time_mode(S& s, int v) { s.time_mode = static_cast<TimeMode>(v); }
int get_beam_curve(const S& s) { return static_cast<int>(s.beam_curve); }
void set_beam_curve(S& s, int v) { s.beam_curve = static_cast<BeamCurve>(v); }

/// The columns every row has.
SettingField row(std::string_view key, F type, std::string_view unit, double lo, double hi,
                 std::array<double, 4> def, G group, uint8_t classes, double step,
                 std::string_view format, std::string_view label, std::string_view tooltip,
                 GeneSpec gene) {
    SettingField f;
    f.key = key;
    f.type = type;
    f.unit = unit;
    f.lo = lo;
    f.hi = hi;
    f.defaults = def;
    f.group = group;
    f.classes = classes;
    f.ui_step = step;
    f.format = format;
    f.label = label;
    f.tooltip = tooltip;
    f.gene = gene;
    return f;
}

SettingField count(std::string_view key, uint32_t S::*m, double lo, double hi,
                   std::array<double, 4> def, G group, uint8_t classes, double step,
                   std::string_view label, std::string_view tooltip, GeneSpec gene = {}) {
    SettingField f = row(key, F::Count, "", lo, hi, def, group, classes, step, "%.0f", label, tooltip, gene);
    f.count = m;
    return f;
}

SettingField number(std::string_view key, float S::*m, std::string_view unit, double lo,
                    double hi, std::array<double, 4> def, G group, uint8_t classes, double step,
                    std::string_view format, std::string_view label, std::string_view tooltip,
                    GeneSpec gene = {}) {
    SettingField f = row(key, F::Number, unit, lo, hi, def, group, classes, step, format, label, tooltip, gene);
    f.number = m;
    return f;
}

SettingField component(std::string_view key, Vec3 S::*v, float Vec3::*c, std::string_view unit,
                       double lo, double hi, std::array<double, 4> def, G group, uint8_t classes,
                       double step, std::string_view label, std::string_view tooltip,
                       GeneSpec gene = {}) {
    SettingField f = row(key, F::Number, unit, lo, hi, def, group, classes, step, "%.2f", label, tooltip, gene);
    f.vec = v;
    f.component = c;
    return f;
}

SettingField flag(std::string_view key, bool S::*m, G group, uint8_t classes,
                  std::string_view label, std::string_view tooltip, GeneSpec gene = {}) {
    SettingField f = row(key, F::Flag, "", 0, 1, all(0), group, classes, 1, "", label, tooltip, gene);
    f.flag = m;
    return f;
}

SettingField choice(std::string_view key, int (*get)(const S&), void (*set)(S&, int),
                    std::span<const std::string_view> names, double def, G group,
                    std::string_view label, std::string_view tooltip, GeneSpec gene = {},
                    uint8_t classes = kAllClasses) {
    SettingField f = row(key, F::Choice, "", 0, static_cast<double>(names.size() - 1), all(def),
                         group, classes, 1, "", label, tooltip, gene);
    f.get_choice = get;
    f.set_choice = set;
    f.choices = names;
    return f;
}

/// Gene helpers: a number drawn in [lo, hi] and stepped by `step` with probability `rate`.
constexpr GeneSpec gene(double lo, double hi, double step, double rate, bool log_scale = false,
                        double keep_default = 0.0) {
    return {true, lo, hi, step, rate, log_scale, keep_default};
}


}  // namespace

const EmissionPattern kEmissionPattern{0.25, 0.04};

namespace {

const std::vector<SettingField>& schema_table() {
  static const std::vector<SettingField> table = [] {
    const GeneSpec size_gene = gene(0.15, 2.0, 0.25, 0.15, true);
    // Inputs: a reset turns each on with its probability; a mutation rarely flips one.
    const GeneSpec age_gene = gene(0, 0.5, 0, 0.02), random_gene = gene(0, 0.6, 0, 0.02),
                   time_gene = gene(0, 0.4, 0, 0.02);
    return std::vector<SettingField>{
        // --- Emission --------------------------------------------------------------------
        count("max_particles", &S::max_particles, 1, 4000000, {2000, 2000, 500, 500}, G::Emission,
              kEmitters, 20, "Particle budget",
              "The most particles (plane: quads) alive at once; emission stops at this cap."),
        number("emission_rate", &S::emission_rate, "per s", 0, 1e7, {300, 300, 60, 60}, G::Emission,
               kEmitters, 5, "%.0f /s", "Emission rate",
               "New particles per second; fractions carry over to the next frame.",
               gene(40, 600, 0.3, 0.1, true)),
        count("burst_count", &S::burst_count, 0, 4000000, all(0), G::Emission, kEmitters, 1,
              "Burst size", "Extra particles emitted at once at the start, and at every burst.",
              gene(0.2, 0.5, 0.3, 0.08, true)),  // with bursts; reset range: shares of the budget
        number("burst_interval", &S::burst_interval, "s", 0, 3600, all(0), G::Emission, kEmitters,
               0.01, "%.2f s", "Time between bursts",
               "Seconds from one burst to the next; 0 bursts once, at the start.",
               gene(0.8, 2.2, 0.25, 0.08, true)),  // with bursts
        number("ttl_min", &S::ttl_min, "s", 0.01, 3600, all(1.5), G::Emission, kAllClasses, 0.02,
               "%.2f s", "Lifetime (shortest)",
               "How long the shortest-lived particles live, in seconds.",
               gene(0.6, 2.5, 0.2, 0.1, true)),
        number("ttl_max", &S::ttl_max, "s", 0.01, 3600, all(2.5), G::Emission, kAllClasses, 0.02,
               "%.2f s", "Lifetime (longest)",
               "How long the longest-lived particles live; at least the shortest lifetime.",
               gene(1.0, 4.0, 0.2, 0.1, true)),
        choice("shape", get_shape, set_shape, kShapeNames, 1, G::Emission, "Spawn shape",
               "Where new particles appear around the centre (beam: how its points scatter).",
               gene(0, kShapeCount - 1, 0, 0.05)),
        component("shape_size.x", &S::shape_size, &Vec3::x, "units", 0, 1000, all(0.3),
                  G::Emission, kAllClasses, 0.01, "Spawn size X",
                  "How wide the spawn shape is (its radius for spheres, disks and rings).",
                  size_gene),
        component("shape_size.y", &S::shape_size, &Vec3::y, "units", 0, 1000, all(0.3),
                  G::Emission, kAllClasses, 0.01, "Spawn size Y",
                  "How tall the spawn shape is (boxes, lines, cones).", size_gene),
        component("shape_size.z", &S::shape_size, &Vec3::z, "units", 0, 1000, all(0.3),
                  G::Emission, kAllClasses, 0.01, "Spawn size Z",
                  "How deep the spawn shape is (boxes).", size_gene),
        // --- Motion ----------------------------------------------------------------------
        number("speed_scale", &S::speed_scale, "", 0, 100, all(1), G::Motion, kAllClasses, 0.01,
               "%.2f", "Speed", "Multiplies every velocity the network gives (S in P += S V T).",
               gene(0.5, 2.0, 0.2, 0.1, true)),
        number("max_speed", &S::max_speed, "units/s", 0, 1000, all(2), G::Motion, kAllClasses,
               0.02, "%.2f u/s", "Top speed",
               "The fastest a particle can move before Speed: velocity = top speed x tanh(output)."),
        choice("velocity_frame", get_frame, set_frame, kFrameNames, 0, G::Motion, "Motion frame",
               "What the network's velocity means: cartesian moves along x, y and z; cylinder "
               "moves out from, along and around an axis (swirls, vortices); sphere moves out "
               "from the centre (bursts).", gene(0, kVelocityFrameCount - 1, 0, 0.03)),
        number("gravity", &S::gravity, "units/s2", -50, 50, all(0), G::Motion, kAllClasses, 0.02,
               "%.2f u/s2", "Gravity",
               "Pulls particles down more the older they get, so jets fall back like fountains "
               "(negative: they float up like smoke).", gene(-1.5, 6, 0.4, 0.06, false, 0.4)),
        // --- Life --------------------------------------------------------------------------
        number("fade_in", &S::fade_in, "", 0, 0.5, all(0.12), G::Life, kAllClasses, 0.005, "%.2f",
               "Fade in", "Share of each particle's life over which it fades in from nothing.",
               gene(0.02, 0.3, 0.04, 0.08)),
        number("fade_out", &S::fade_out, "", 0, 1, all(0.45), G::Life, kAllClasses, 0.005, "%.2f",
               "Fade out", "Share of each particle's life at its end over which it fades away "
               "(0: it vanishes at once).", gene(0.2, 0.8, 0.08, 0.08)),
        number("size_start", &S::size_start, "", 0, 4, all(0.7), G::Life, kAllClasses, 0.01, "%.2f",
               "Size at birth", "How big a particle is when it appears, times the particle size.",
               gene(0.2, 1.6, 0.2, 0.08, true)),
        number("size_end", &S::size_end, "", 0, 4, all(1.3), G::Life, kAllClasses, 0.01, "%.2f",
               "Size at death", "How big a particle is when it dies, times the particle size; "
               "it grows or shrinks evenly over its life.", gene(0.1, 2.5, 0.2, 0.08, true)),
        // --- Look ------------------------------------------------------------------------
        number("particle_size", &S::particle_size, "units", 0, 100, all(0.3), G::Look, kAllClasses,
               0.002, "%.3f", "Particle size", "Width of each particle sprite (beam: ribbon width).",
               gene(0.12, 0.5, 0.2, 0.1, true)),
        choice("blend", get_blend, set_blend, kBlendNames, 0, G::Look, "Blend",
               "Additive glows where particles overlap; alpha layers them like paint."),
        [] {
            SettingField f = row("texture", F::Text, "", 0, 4096, all(0), G::Look, kAllClasses, 0, "",
                                 "Texture", "An image file for each particle, relative to the effect "
                                            "file; empty uses the built-in soft glow.", {});
            f.text = &S::texture;
            return f;
        }(),
        // --- Beam ------------------------------------------------------------------------
        component("beam_target.x", &S::beam_target, &Vec3::x, "units", -1000, 1000,
                  {4, 4, 4, 4}, G::Beam, kBeam, 0.05, "Target X",
                  "Where the beams aim, left to right from the effect's centre."),
        component("beam_target.y", &S::beam_target, &Vec3::y, "units", -1000, 1000, all(0),
                  G::Beam, kBeam, 0.05, "Target height", "Where the beams aim, in height."),
        component("beam_target.z", &S::beam_target, &Vec3::z, "units", -1000, 1000, all(0),
                  G::Beam, kBeam, 0.05, "Target Z", "Where the beams aim, front to back."),
        count("beams_per_system", &S::beams_per_system, 1, 1000000, all(3), G::Beam, kBeam, 0.1,
              "Beams", "How many beams are alive at once."),
        count("control_points", &S::control_points, 2, 32, all(6), G::Beam, kBeam, 0.1,
              "Bend points", "Points along each beam that the network moves; more bend more."),
        flag("beam_pin_ends", &S::beam_pin_ends, G::Beam, kBeam, "Pin ends",
             "Keep each beam's first point at the effect and its last at the target."),
        choice("beam_curve", get_beam_curve, set_beam_curve, kBeamCurveNames, 0, G::Beam, "Beam shape",
               "bezier: one smooth curve; spline: bends through every point; polyline: straight "
               "segments, jagged like lightning.", gene(0, kBeamCurveCount - 1, 0, 0.06), kBeam),
        // --- Plane -----------------------------------------------------------------------
        number("quad_size", &S::quad_size, "units", 0.001, 100, all(0.4), G::Plane, kPlane, 0.01,
               "%.2f", "Quad size", "Side of the square each quad starts as."),
        number("rise_speed", &S::rise_speed, "units/s", -100, 100, all(0.5), G::Plane, kPlane,
               0.01, "%.2f u/s", "Rise speed", "How fast every quad rises (negative: sinks)."),
        // --- Trail -----------------------------------------------------------------------
        count("trail_length", &S::trail_length, 1, 256, all(16), G::Trail, kTrail, 0.2,
              "Trail length", "How many points each particle's trail keeps."),
        number("trail_interval", &S::trail_interval, "s", 0.001, 10, all(0.05), G::Trail, kTrail,
               0.002, "%.3f s", "Trail spacing", "Seconds between two points of a trail."),
        number("trail_size", &S::trail_size, "", 0, 10, all(0.5), G::Trail, kTrail, 0.01, "%.2f",
               "Trail point size", "Size of a new trail point, as a fraction of the particle's."),
        // --- Network ---------------------------------------------------------------------
        flag("input_age", &S::input_age, G::Network, kAllClasses, "Input: age",
             "The network also sees how far through its life each particle is.", age_gene),
        flag("input_random", &S::input_random, G::Network, kAllClasses, "Input: random",
             "The network also sees a random number fixed per particle.", random_gene),
        flag("input_time", &S::input_time, G::Network, kAllClasses, "Input: time",
             "The network also sees the time: a phase that repeats every loop period (or the "
             "seconds since the effect started, when the time runs since the start).", time_gene),
        choice("time_mode", get_time_mode, set_time_mode, kTimeModeNames, 0, G::Network, "Time",
               "loop: the time the network sees repeats every loop period, so the effect never "
               "drifts and a game can loop it; since start: it counts the seconds since the effect "
               "started, so the effect keeps changing (files made before time looped)."),
        number("loop_period", &S::loop_period, "s", 0.5, 60, all(4), G::Network, kAllClasses, 0.02,
               "%.2f s", "Loop period",
               "Seconds after which the time the network sees comes round again: the length of "
               "the effect's loop (with the time input on and the time looping).",
               gene(1, 8, 0.2, 0.08, true)),
        flag("output_size", &S::output_size, G::Network, kAllClasses, "Output: size",
             "The network also sets each particle's size."),
        flag("output_alpha", &S::output_alpha, G::Network, kAllClasses, "Output: opacity",
             "The network also sets each particle's opacity."),
        flag("output_rise", &S::output_rise, G::Network, kPlane, "Output: corner rise",
             "The network also lifts each corner of a quad on its own, so quads ripple and "
             "tumble.", gene(0, 0.35, 0, 0.03)),
    };
  }();
  return table;
}

}  // namespace

std::string_view group_name(Group g) {
    static constexpr std::array<std::string_view, kGroupCount> kNames = {
        "Emission", "Motion", "Life", "Look", "Beam", "Plane", "Trail", "Network"};
    return kNames.at(static_cast<size_t>(g));
}

std::span<const SettingField> settings_schema() { return schema_table(); }

const SettingField* find_setting(std::string_view key) {
    for (const SettingField& f : settings_schema())
        if (f.key == key) return &f;
    return nullptr;
}

double field_value(const EffectSettings& s, const SettingField& f) {
    switch (f.type) {
        case FieldType::Count: return s.*f.count;
        case FieldType::Number: return f.component ? (s.*f.vec).*f.component : s.*f.number;
        case FieldType::Flag: return s.*f.flag ? 1.0 : 0.0;
        case FieldType::Choice: return f.get_choice(s);
        case FieldType::Text: return 0.0;
    }
    return 0.0;
}

void set_field_value(EffectSettings& s, const SettingField& f, double v) {
    switch (f.type) {
        case FieldType::Count:
            s.*f.count = static_cast<uint32_t>(std::llround(std::max(0.0, std::min(v, 4294967295.0))));
            break;
        case FieldType::Number:
            if (f.component) (s.*f.vec).*f.component = static_cast<float>(v);
            else s.*f.number = static_cast<float>(v);
            break;
        case FieldType::Flag: s.*f.flag = v != 0.0; break;
        case FieldType::Choice: f.set_choice(s, static_cast<int>(v)); break;
        case FieldType::Text: break;
    }
}

std::span<const std::string_view> shape_names() { return kShapeNames; }
std::span<const std::string_view> blend_names() { return kBlendNames; }
std::span<const std::string_view> beam_curve_names() { return kBeamCurveNames; }
std::span<const std::string_view> velocity_frame_names() { return kFrameNames; }

}  // namespace neatfx::fx
