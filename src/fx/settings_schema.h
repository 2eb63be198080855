// The settings schema: one row per effect setting with its file key, type, unit, range, default
// per class, editor group, step and format, designer label and tooltip, and how a reset draws it
// and offspring mutate it when it is a per-candidate gene. Everything that reads, writes, checks,
// shows or evolves a setting goes through this table (docs/architecture.md, "Settings").
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "fx/settings.h"

namespace neatfx::fx {

enum class FieldType : uint8_t {
    Count,   ///< uint32_t
    Number,  ///< float (a Vec3 component is one Number row)
    Flag,    ///< bool
    Choice,  ///< an enum, written as its name
    Text,    ///< std::string; hi = most bytes
};

/// Where the editor shows a field.
enum class Group : uint8_t { Emission, Motion, Life, Look, Beam, Plane, Trail, Network };
inline constexpr int kGroupCount = 8;
std::string_view group_name(Group g);

/// Bit of class `c` in SettingField::classes.
constexpr uint8_t class_bit(EffectClass c) { return static_cast<uint8_t>(1u << static_cast<int>(c)); }
inline constexpr uint8_t kAllClasses = 0x0F;

/// How a per-candidate gene is drawn by a reset and varied in offspring. Number and Count: a
/// reset keeps the class default with probability `keep_default`, else draws uniformly in
/// [reset_lo, reset_hi] (on a log scale when `log_scale`); a mutation adds a gaussian step of
/// `step` (log units when log_scale) with probability `rate`. Flag: a reset sets it with
/// probability reset_hi, a mutation flips it with probability `rate`. Choice: a reset draws an
/// index in [reset_lo, reset_hi], a mutation redraws with probability `rate`. The emission
/// pattern's rows (emission_rate for a stream, burst_count and burst_interval for bursts) are
/// drawn and stepped only in their pattern, burst_count's reset range in shares of the particle
/// budget (EmissionPattern).
struct GeneSpec {
    bool gene = false;  ///< false: designer-fixed (the same for all nine and the next reset)
    double reset_lo = 0.0, reset_hi = 0.0;
    double step = 0.0;
    double rate = 0.0;
    bool log_scale = false;
    double keep_default = 0.0;
};

/// The emission pattern, one gene over the rows above: a steady stream (burst_count 0), or bursts
/// (emission_rate 0). A reset draws bursts with probability `bursts`; a mutation switches the
/// pattern with probability `rate` times the strength, drawing the new pattern's rows afresh.
struct EmissionPattern {
    double bursts = 0.0;
    double rate = 0.0;
};
extern const EmissionPattern kEmissionPattern;  ///< chosen with `neatfx bench evolve`

struct SettingField {
    std::string_view key;  ///< file key; "shape_size.x" is the x of the object "shape_size"
    FieldType type = FieldType::Number;
    std::string_view unit;  ///< "s", "units", "units/s", "per s", "" (dimensionless)
    double lo = 0.0, hi = 0.0;  ///< inclusive range (Choice: index; Text: hi = most bytes)
    std::array<double, kEffectClassCount> defaults{};  ///< per class (Flag 0/1, Choice index)
    Group group = Group::Emission;
    uint8_t classes = kAllClasses;  ///< classes that use it (the others store and check it)
    double ui_step = 0.01;          ///< editor drag speed, units per pixel
    std::string_view format;        ///< editor number format ("%.2f s")
    std::string_view label;         ///< for designers ("Time to live (shortest)")
    std::string_view tooltip;       ///< one or two sentences
    GeneSpec gene;

    // Exactly one access path, by type.
    uint32_t EffectSettings::*count = nullptr;
    float EffectSettings::*number = nullptr;  ///< a plain float, or with `component` a Vec3's
    Vec3 EffectSettings::*vec = nullptr;
    float Vec3::*component = nullptr;
    bool EffectSettings::*flag = nullptr;
    int (*get_choice)(const EffectSettings&) = nullptr;
    void (*set_choice)(EffectSettings&, int) = nullptr;
    std::span<const std::string_view> choices;  ///< Choice: names by index
    std::string EffectSettings::*text = nullptr;

    bool applies_to(EffectClass c) const { return (classes & class_bit(c)) != 0; }
};

/// Every setting, in file order.
std::span<const SettingField> settings_schema();

/// The row with this key, or nullptr.
const SettingField* find_setting(std::string_view key);

/// A Count, Number, Flag (0/1) or Choice (index) field's value as a double.
double field_value(const EffectSettings& s, const SettingField& f);
/// Sets such a field (Count rounded, Choice truncated; no range check).
void set_field_value(EffectSettings& s, const SettingField& f, double v);

/// The names of the choices (shapes, blend modes) as the schema lists them.
std::span<const std::string_view> shape_names();
std::span<const std::string_view> blend_names();
std::span<const std::string_view> beam_curve_names();
std::span<const std::string_view> velocity_frame_names();

}  // namespace neatfx::fx
