// Pinned genes (evo/pins.h).
#include "evo/pins.h"

#include <algorithm>
#include <cmath>

#include "evo/genes.h"

namespace neatfx::evo {

namespace {

/// The place of a row of the schema table (pins are kept in that order).
size_t schema_index(const fx::SettingField* f) {
    return static_cast<size_t>(f - fx::settings_schema().data());
}

bool in_schema(const fx::SettingField* f) {
    for (const fx::SettingField& row : fx::settings_schema())
        if (&row == f) return true;
    return false;
}

/// Sets (or replaces) the pin of `f`, keeping schema order.
void put(Pins& pins, const fx::SettingField& f, double value) {
    const auto it = std::lower_bound(pins.begin(), pins.end(), schema_index(&f),
                                     [](const Pin& p, size_t i) { return schema_index(p.field) < i; });
    if (it != pins.end() && it->field == &f) it->value = value;
    else pins.insert(it, Pin{&f, value});
}

}  // namespace

std::string check_pins(std::span<const Pin> pins, fx::EffectClass cls) {
    for (size_t k = 0; k < pins.size(); ++k) {
        const std::string w = "pins[" + std::to_string(k) + "]";
        const fx::SettingField* f = pins[k].field;
        if (!in_schema(f)) return w + ": not a setting";
        const std::string key(f->key);
        if (!is_gene(*f)) return w + ": " + key + " is the same for all nine, not a gene that can be pinned";
        if (!f->applies_to(cls)) return w + ": " + key + " is not a setting of the " + std::string(fx::class_name(cls)) + " class";
        for (size_t e = 0; e < k; ++e)
            if (pins[e].field == f) return w + ": " + key + " is pinned twice";
        const double v = pins[k].value;
        const double lo = f->type == fx::FieldType::Number ? static_cast<float>(f->lo) : f->lo;
        const double hi = f->type == fx::FieldType::Number ? static_cast<float>(f->hi) : f->hi;
        if (!(v >= lo && v <= hi)) return w + ": " + key + " is pinned outside its range";
        if (f->type != fx::FieldType::Number && v != std::floor(v)) return w + ": " + key + " is pinned at a fraction";
    }
    return "";
}

Pins pin_fields(Pins pins, std::span<const fx::SettingField* const> fields, const fx::EffectSettings& s,
                fx::EffectClass cls) {
    for (const fx::SettingField* f : fields) {
        if (!in_schema(f) || !is_gene(*f) || !f->applies_to(cls)) continue;
        if (!in_emission_pattern(*f)) {
            put(pins, *f, fx::field_value(s, *f));
            continue;
        }
        for (const fx::SettingField& row : fx::settings_schema())
            if (in_emission_pattern(row)) put(pins, row, fx::field_value(s, row));
    }
    return pins;
}

Pins unpin(Pins pins, std::string_view key) {
    const Pin* p = find_pin(pins, key);
    if (p == nullptr) return pins;
    const bool pattern = in_emission_pattern(*p->field);
    std::erase_if(pins, [&](const Pin& x) { return x.field->key == key || (pattern && in_emission_pattern(*x.field)); });
    return pins;
}

const Pin* find_pin(std::span<const Pin> pins, std::string_view key) {
    for (const Pin& p : pins)
        if (p.field->key == key) return &p;
    return nullptr;
}

bool apply_pins(fx::EffectSettings& s, std::span<const Pin> pins) {
    if (pins.empty()) return false;
    const fx::EffectSettings before = s;
    for (const Pin& p : pins) fx::set_field_value(s, *p.field, p.value);
    if (s.ttl_max < s.ttl_min) {
        if (find_pin(pins, "ttl_max") != nullptr && find_pin(pins, "ttl_min") == nullptr) s.ttl_min = s.ttl_max;
        else s.ttl_max = s.ttl_min;
    }
    return s != before;
}

}  // namespace neatfx::evo
