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

SettingField count(std::string_view key, uint32_t S::*m, double lo, double hi,
                   std::array<double, 4> def, G group, uint8_t classes, double step,
                   std::string_view label, std::string_view tooltip, GeneSpec gene = {}) {
    SettingField f{.key = key, .type = F::Count, .unit = "", .lo = lo, .hi = hi, .defaults = def,
                   .group = group, .classes = classes, .ui_step = step, .format = "%.0f",
                   .label = label, .tooltip = tooltip, .gene = gene};
    f.count = m;
    return f;
}

SettingField number(std::string_view key, float S::*m, std::string_view unit, double lo,
                    double hi, std::array<double, 4> def, G group, uint8_t classes, double step,
                    std::string_view format, std::string_view label, std::string_view tooltip,
                    GeneSpec gene = {}) {
    SettingField f{.key = key, .type = F::Number, .unit = unit, .lo = lo, .hi = hi,
                   .defaults = def, .group = group, .classes = classes, .ui_step = step,
                   .format = format, .label = label, .tooltip = tooltip, .gene = gene};
    f.number = m;
    return f;
}

SettingField component(std::string_view key, Vec3 S::*v, float Vec3::*c, std::string_view unit,
                       double lo, double hi, std::array<double, 4> def, G group, uint8_t classes,
                       double step, std::string_view label, std::string_view tooltip,
                       GeneSpec gene = {}) {
    SettingField f{.key = key, .type = F::Number, .unit = unit, .lo = lo, .hi = hi,
                   .defaults = def, .group = group, .classes = classes, .ui_step = step,
                   .format = "%.2f", .label = label, .tooltip = tooltip, .gene = gene};
    f.vec = v;
    f.component = c;
    return f;
}

SettingField flag(std::string_view key, bool S::*m, G group, uint8_t classes,
                  std::string_view label, std::string_view tooltip, GeneSpec gene = {}) {
    SettingField f{.key = key, .type = F::Flag, .unit = "", .lo = 0, .hi = 1, .defaults = all(0),
                   .group = group, .classes = classes, .ui_step = 1, .format = "",
                   .label = label, .tooltip = tooltip, .gene = gene};
    f.flag = m;
    return f;
}

SettingField choice(std::string_view key, int (*get)(const S&), void (*set)(S&, int),
                    std::span<const std::string_view> names, double def, G group,
                    std::string_view label, std::string_view tooltip, GeneSpec gene = {}) {
    SettingField f{.key = key, .type = F::Choice, .unit = "", .lo = 0,
                   .hi = static_cast<double>(names.size() - 1), .defaults = all(def),
                   .group = group, .classes = kAllClasses, .ui_step = 1, .format = "",
                   .label = label, .tooltip = tooltip, .gene = gene};
    f.get_choice = get;
    f.set_choice = set;
    f.choices = names;
    return f;
}

/// Gene helpers: a number drawn in [lo, hi] and stepped by `step` with probability `rate`.
constexpr GeneSpec gene(double lo, double hi, double step, double rate, bool log_scale = false) {
    return {true, lo, hi, step, rate, log_scale};
}

const std::vector<SettingField>& schema_table() {
  static const std::vector<SettingField> table = [] {
    const GeneSpec size_gene = gene(0.05, 1.0, 0.25, 0.15, true);
    const GeneSpec input_gene = gene(0, 0.3, 0, 0.02);  // on in 30% of resets, rarely flipped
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
              "Burst size", "Extra particles emitted at once at the start, and at every burst."),
        number("burst_interval", &S::burst_interval, "s", 0, 3600, all(0), G::Emission, kEmitters,
               0.01, "%.2f s", "Time between bursts",
               "Seconds from one burst to the next; 0 bursts once, at the start."),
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
        // --- Look ------------------------------------------------------------------------
        number("particle_size", &S::particle_size, "units", 0, 100, all(0.3), G::Look, kAllClasses,
               0.002, "%.3f", "Particle size", "Width of each particle sprite (beam: ribbon width).",
               gene(0.12, 0.5, 0.2, 0.1, true)),
        choice("blend", get_blend, set_blend, kBlendNames, 0, G::Look, "Blend",
               "Additive glows where particles overlap; alpha layers them like paint."),
        [] {
            SettingField f{.key = "texture", .type = F::Text, .unit = "", .lo = 0, .hi = 4096,
                           .defaults = all(0), .group = G::Look, .classes = kAllClasses,
                           .ui_step = 0, .format = "", .label = "Texture",
                           .tooltip = "An image file for each particle, relative to the effect "
                                      "file; empty uses the built-in soft glow."};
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
             "The network also sees how far through its life each particle is (changes the "
             "network: applies from the next reset).", input_gene),
        flag("input_random", &S::input_random, G::Network, kAllClasses, "Input: random",
             "The network also sees a random number fixed per particle (from the next reset).",
             input_gene),
        flag("input_time", &S::input_time, G::Network, kAllClasses, "Input: time",
             "The network also sees the seconds since the effect started (from the next reset).",
             input_gene),
        flag("output_size", &S::output_size, G::Network, kAllClasses, "Output: size",
             "The network also sets each particle's size (from the next reset)."),
        flag("output_alpha", &S::output_alpha, G::Network, kAllClasses, "Output: opacity",
             "The network also sets each particle's opacity (from the next reset)."),
    };
  }();
  return table;
}

}  // namespace

std::string_view group_name(Group g) {
    static constexpr std::array<std::string_view, kGroupCount> kNames = {
        "Emission", "Motion", "Look", "Beam", "Plane", "Trail", "Network"};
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

}  // namespace neatfx::fx
