// Ranges, validation, clamping and names of the effect settings.
#include "fx/settings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace neatfx::fx {

namespace {

constexpr size_t kMaxTexturePath = 4096;

/// A float field with its range.
struct FloatField {
    const char* name;
    float EffectSettings::*member;
    float lo, hi;
};

/// A Vec3 component.
struct Vec3Field {
    const char* name;
    Vec3 EffectSettings::*member;
    float Vec3::*component;
    float lo, hi;
};

struct UintField {
    const char* name;
    uint32_t EffectSettings::*member;
    uint32_t lo, hi;
};

using S = EffectSettings;

constexpr std::array kFloatFields = {
    FloatField{"emission_rate", &S::emission_rate, 0.0f, 1e7f},
    FloatField{"burst_interval", &S::burst_interval, 0.0f, 3600.0f},
    FloatField{"ttl_min", &S::ttl_min, 0.01f, 3600.0f},
    FloatField{"ttl_max", &S::ttl_max, 0.01f, 3600.0f},
    FloatField{"speed_scale", &S::speed_scale, 0.0f, 100.0f},
    FloatField{"max_speed", &S::max_speed, 0.0f, 1000.0f},
    FloatField{"particle_size", &S::particle_size, 0.0f, 100.0f},
    FloatField{"quad_size", &S::quad_size, 0.001f, 100.0f},
    FloatField{"rise_speed", &S::rise_speed, -100.0f, 100.0f},
    FloatField{"trail_interval", &S::trail_interval, 0.001f, 10.0f},
    FloatField{"trail_size", &S::trail_size, 0.0f, 10.0f},
};

constexpr std::array kVec3Fields = {
    Vec3Field{"shape_size.x", &S::shape_size, &Vec3::x, 0.0f, 1000.0f},
    Vec3Field{"shape_size.y", &S::shape_size, &Vec3::y, 0.0f, 1000.0f},
    Vec3Field{"shape_size.z", &S::shape_size, &Vec3::z, 0.0f, 1000.0f},
    Vec3Field{"beam_target.x", &S::beam_target, &Vec3::x, -1000.0f, 1000.0f},
    Vec3Field{"beam_target.y", &S::beam_target, &Vec3::y, -1000.0f, 1000.0f},
    Vec3Field{"beam_target.z", &S::beam_target, &Vec3::z, -1000.0f, 1000.0f},
};

constexpr std::array kUintFields = {
    UintField{"max_particles", &S::max_particles, 1, 4000000},
    UintField{"burst_count", &S::burst_count, 0, 4000000},
    UintField{"beams_per_system", &S::beams_per_system, 1, 1000000},
    UintField{"control_points", &S::control_points, 2, 32},
    UintField{"trail_length", &S::trail_length, 1, 256},
};

std::string range_error(const char* name, double value, double lo, double hi) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: %g is out of range [%g, %g]", name, value, lo, hi);
    return buf;
}

template <class E, size_t N>
std::optional<E> from_name(std::string_view name, const std::array<std::string_view, N>& names) {
    for (size_t i = 0; i < N; ++i)
        if (names[i] == name) return static_cast<E>(i);
    return std::nullopt;
}

constexpr std::array<std::string_view, kEffectClassCount> kClassNames = {"generic", "beam",
                                                                         "plane", "trail"};
constexpr std::array<std::string_view, kShapeCount> kShapeNames = {
    "point", "sphere", "sphere_surface", "box", "disk", "ring", "line", "cone"};
constexpr std::array<std::string_view, kBlendModeCount> kBlendNames = {"additive", "alpha"};

}  // namespace

EffectSettings default_settings(EffectClass cls) {
    EffectSettings s;
    if (cls == EffectClass::Plane) {
        s.max_particles = 500;
        s.emission_rate = 60.0f;
    }
    if (cls == EffectClass::Trail) {
        s.max_particles = 500;
        s.emission_rate = 60.0f;
    }
    return s;
}

std::string validate_settings(const EffectSettings& s) {
    for (const UintField& f : kUintFields) {
        const uint32_t v = s.*f.member;
        if (v < f.lo || v > f.hi) return range_error(f.name, v, f.lo, f.hi);
    }
    for (const FloatField& f : kFloatFields) {
        const float v = s.*f.member;
        if (!(v >= f.lo && v <= f.hi)) return range_error(f.name, v, f.lo, f.hi);
    }
    for (const Vec3Field& f : kVec3Fields) {
        const float v = (s.*f.member).*f.component;
        if (!(v >= f.lo && v <= f.hi)) return range_error(f.name, v, f.lo, f.hi);
    }
    if (s.ttl_max < s.ttl_min) return "ttl_max: must be at least ttl_min";
    if (static_cast<int>(s.shape) >= kShapeCount) return "shape: unknown shape";
    if (static_cast<int>(s.blend) >= kBlendModeCount) return "blend: unknown blend mode";
    if (s.texture.size() > kMaxTexturePath) return "texture: path longer than 4096 characters";
    if (uint64_t{s.max_particles} * s.trail_length > kMaxTrailPoints)
        return "trail_length: max_particles * trail_length must be at most 16777216";
    if (uint64_t{s.beams_per_system} * s.control_points > kMaxBeamPoints)
        return "beams_per_system: beams_per_system * control_points must be at most 8388608";
    return {};
}

EffectSettings clamp_settings(EffectSettings s) {
    const EffectSettings d;
    for (const UintField& f : kUintFields) s.*f.member = std::clamp(s.*f.member, f.lo, f.hi);
    for (const FloatField& f : kFloatFields) {
        float& v = s.*f.member;
        v = std::isnan(v) ? d.*f.member : std::clamp(v, f.lo, f.hi);
    }
    for (const Vec3Field& f : kVec3Fields) {
        float& v = (s.*f.member).*f.component;
        v = std::isnan(v) ? (d.*f.member).*f.component : std::clamp(v, f.lo, f.hi);
    }
    s.ttl_max = std::max(s.ttl_max, s.ttl_min);
    if (static_cast<int>(s.shape) >= kShapeCount) s.shape = d.shape;
    if (static_cast<int>(s.blend) >= kBlendModeCount) s.blend = d.blend;
    if (uint64_t{s.max_particles} * s.trail_length > kMaxTrailPoints)
        s.trail_length = static_cast<uint32_t>(kMaxTrailPoints / s.max_particles);
    if (uint64_t{s.beams_per_system} * s.control_points > kMaxBeamPoints)
        s.beams_per_system = static_cast<uint32_t>(kMaxBeamPoints / s.control_points);
    return s;
}

std::string_view class_name(EffectClass c) { return kClassNames.at(static_cast<size_t>(c)); }
std::string_view shape_name(Shape s) { return kShapeNames.at(static_cast<size_t>(s)); }
std::string_view blend_name(BlendMode b) { return kBlendNames.at(static_cast<size_t>(b)); }

std::optional<EffectClass> class_from_name(std::string_view name) {
    return from_name<EffectClass>(name, kClassNames);
}
std::optional<Shape> shape_from_name(std::string_view name) {
    return from_name<Shape>(name, kShapeNames);
}
std::optional<BlendMode> blend_from_name(std::string_view name) {
    return from_name<BlendMode>(name, kBlendNames);
}

}  // namespace neatfx::fx
