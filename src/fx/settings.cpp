// Defaults, validation, clamping and names of the effect settings, all from the schema table.
#include "fx/settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "fx/effect_class.h"
#include "fx/settings_schema.h"

namespace neatfx::fx {

namespace {

std::string range_error(std::string_view name, double value, double lo, double hi) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.*s: %g is out of range [%g, %g]", static_cast<int>(name.size()),
                  name.data(), value, lo, hi);
    return buf;
}

template <class E>
std::optional<E> from_name(std::string_view name, std::span<const std::string_view> names) {
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<E>(i);
    return std::nullopt;
}

std::string_view name_at(std::span<const std::string_view> names, size_t i) {
    if (i >= names.size()) throw std::out_of_range("fx: no name for enum value " + std::to_string(i));
    return names[i];
}

}  // namespace

EffectSettings default_settings(EffectClass cls) {
    EffectSettings s;
    const size_t c = static_cast<size_t>(cls) < kEffectClassCount ? static_cast<size_t>(cls) : 0;
    for (const SettingField& f : settings_schema())
        if (f.type != FieldType::Text) set_field_value(s, f, f.defaults[c]);
    return s;
}

std::string validate_settings(const EffectSettings& s) {
    for (const SettingField& f : settings_schema()) {
        if (f.type == FieldType::Text) {
            if ((s.*f.text).size() > f.hi)
                return std::string(f.key) + ": longer than " + std::to_string(static_cast<int>(f.hi)) + " bytes";
            continue;
        }
        // Numbers live as floats: a bound that is not a float (0.01) is compared as the float
        // nearest it, so clamping to a bound always validates.
        const double v = field_value(s, f);
        const double lo = f.type == FieldType::Number ? static_cast<float>(f.lo) : f.lo;
        const double hi = f.type == FieldType::Number ? static_cast<float>(f.hi) : f.hi;
        if (!(v >= lo && v <= hi)) {
            if (f.type == FieldType::Choice) {
                std::string names;
                for (std::string_view n : f.choices) names += (names.empty() ? "" : ", ") + std::string(n);
                return std::string(f.key) + ": not one of " + names;
            }
            return range_error(f.key, v, f.lo, f.hi);
        }
    }
    if (s.ttl_max < s.ttl_min) return "ttl_max: must be at least ttl_min";
    if (uint64_t{s.max_particles} * s.trail_length > kMaxTrailPoints)
        return "trail_length: max_particles * trail_length must be at most 16777216";
    if (uint64_t{s.beams_per_system} * s.control_points > kMaxBeamPoints)
        return "beams_per_system: beams_per_system * control_points must be at most 8388608";
    return {};
}

EffectSettings clamp_settings(EffectSettings s, EffectClass cls) {
    const size_t c = static_cast<size_t>(cls) < kEffectClassCount ? static_cast<size_t>(cls) : 0;
    for (const SettingField& f : settings_schema()) {
        if (f.type == FieldType::Text) continue;
        const double v = field_value(s, f);
        set_field_value(s, f, std::isnan(v) ? f.defaults[c] : std::clamp(v, f.lo, f.hi));
    }
    s.ttl_max = std::max(s.ttl_max, s.ttl_min);
    if (uint64_t{s.max_particles} * s.trail_length > kMaxTrailPoints)
        s.trail_length = static_cast<uint32_t>(kMaxTrailPoints / s.max_particles);
    if (uint64_t{s.beams_per_system} * s.control_points > kMaxBeamPoints)
        s.beams_per_system = static_cast<uint32_t>(kMaxBeamPoints / s.control_points);
    return s;
}

std::string_view class_name(EffectClass c) { return class_info(c).name; }
std::string_view shape_name(Shape s) { return name_at(shape_names(), static_cast<size_t>(s)); }
std::string_view blend_name(BlendMode b) { return name_at(blend_names(), static_cast<size_t>(b)); }
std::string_view beam_curve_name(BeamCurve c) { return name_at(beam_curve_names(), static_cast<size_t>(c)); }

std::optional<EffectClass> class_from_name(std::string_view name) {
    for (const EffectClass c : kEffectClasses)
        if (class_info(c).name == name) return c;
    return std::nullopt;
}
std::optional<Shape> shape_from_name(std::string_view name) {
    return from_name<Shape>(name, shape_names());
}
std::optional<BlendMode> blend_from_name(std::string_view name) {
    return from_name<BlendMode>(name, blend_names());
}
std::optional<BeamCurve> beam_curve_from_name(std::string_view name) {
    return from_name<BeamCurve>(name, beam_curve_names());
}

}  // namespace neatfx::fx
