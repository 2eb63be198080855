// Pins: settings genes the designer set by hand, each held at the designer's value. Breeding
// (evo::mutate, evo::offspring, and so every pool and pick of evo/variation.h) and resets give
// every candidate the pinned values, so what a designer set is what offspring keep until it is
// unpinned (docs/architecture.md, "Pins").
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fx/settings.h"
#include "fx/settings_schema.h"

namespace neatfx::evo {

/// One pinned gene: its schema row and the value (fx::field_value: a Flag 0/1, a Choice index).
struct Pin {
    const fx::SettingField* field = nullptr;
    double value = 0.0;

    friend bool operator==(const Pin&, const Pin&) = default;
};

/// A set of pins, one per row, in schema order.
using Pins = std::vector<Pin>;

/// "" when every pin is a gene row of class `cls` (evo::is_gene, applies_to), once, with a value
/// its row allows (in range; a whole number for a Count, Flag or Choice); else
/// "pins[k]: what is wrong" (the key named).
std::string check_pins(std::span<const Pin> pins, fx::EffectClass cls);

/// `pins` with each gene row of `fields` that class `cls` uses pinned at its value in `s` (an
/// earlier pin of the row is replaced). A row of the emission pattern pins the pattern's three
/// rows together (fx::kEmissionPattern: one gene). Other rows are ignored.
Pins pin_fields(Pins pins, std::span<const fx::SettingField* const> fields, const fx::EffectSettings& s,
                fx::EffectClass cls);

/// `pins` without the pin of row `key` (and of the rest of its emission pattern).
Pins unpin(Pins pins, std::string_view key);

/// The pin of row `key`, or nullptr.
const Pin* find_pin(std::span<const Pin> pins, std::string_view key);

/// Gives `s` every pinned value. An unpinned lifetime then moves to keep ttl_max >= ttl_min (the
/// longest is raised, or the shortest lowered when only the longest is pinned). True if `s`
/// changed. The caller refits the genome when the network's ports changed (evo::fit_to_layout).
bool apply_pins(fx::EffectSettings& s, std::span<const Pin> pins);

}  // namespace neatfx::evo
