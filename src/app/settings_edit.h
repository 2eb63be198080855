// What the settings panel commits (pure, no ImGui): which fields a designer changed, each target
// candidate's own settings with just those fields taken over, and an invalid combination made
// valid with a sentence in the schema's words saying what moved and why.
#pragma once

#include <string>
#include <vector>

#include "fx/settings.h"
#include "fx/settings_schema.h"

namespace neatfx::app {

/// The fields of class `cls` whose values differ between `before` and `after`: the genes when
/// `genes`, else the designer-fixed fields (evo::is_gene).
std::vector<const fx::SettingField*> changed_fields(const fx::EffectSettings& before, const fx::EffectSettings& after,
                                                    fx::EffectClass cls, bool genes);

/// `base` with the values of `fields` taken from `from`.
fx::EffectSettings with_fields(fx::EffectSettings base, const fx::EffectSettings& from,
                               const std::vector<const fx::SettingField*>& fields);

/// A fx::validate_settings message in designer words: each field key becomes its label
/// ("ttl_max: must be at least ttl_min" -> "Lifetime (longest): must be at least Lifetime (shortest)").
std::string designer_words(const std::string& message);

/// Makes `s` valid for class `cls` (fx::clamp_settings). "" when it was; else one sentence per
/// field that moved: "Lifetime (longest) is now 3.00 s: it must be at least Lifetime (shortest)."
std::string make_valid(fx::EffectSettings& s, fx::EffectClass cls);

/// The field's value as the editor shows it (its schema format: "1.50 s").
std::string format_value(const fx::SettingField& f, double v);

}  // namespace neatfx::app
