// The settings genes of a candidate (fx/settings_schema.h, GeneSpec): drawn per candidate by a
// reset, inherited by offspring and mutated with a small probability next to the genome; when
// the input set changes, the genome gains or loses those inputs' nodes.
#pragma once

#include <span>

#include <optional>
#include <string>

#include "fx/effect.h"
#include "fx/settings_schema.h"
#include "neat/random.h"

namespace neatfx::evo {

/// Draws every gene of `s` for class `cls` from the schema's reset ranges (designer-fixed fields
/// are left as they are), and an emission pattern: a steady stream or, in about one reset in
/// four, bursts. `paper_layouts`: the network options stay off (the paper's inputs and outputs).
void draw_genes(fx::EffectSettings& s, fx::EffectClass cls, bool paper_layouts, Rng& rng);

/// Mutates each gene with its schema rate times `strength` (steps times strength too); returns
/// true if a setting changed. `paper_layouts` keeps the network options as they are.
bool mutate_genes(fx::EffectSettings& s, fx::EffectClass cls, double strength, bool paper_layouts, Rng& rng);

/// The settings at convex `weights` (>= 0, summing to 1) of `parts`, for the slider gallery and
/// its plane: numbers and counts the weighted mean (geometric where the schema mutates them on a
/// log scale), the rest (flags, choices, designer-fixed fields, and an emission pattern that
/// differs) from the part of the largest weight (the later of a tie).
fx::EffectSettings blend_genes(std::span<const fx::EffectSettings* const> parts, std::span<const double> weights,
                               fx::EffectClass cls);

/// Which settings an edit changes: the per-candidate genes or the designer-fixed rest.
enum class SettingsPart : uint8_t { Genes, Fixed };

/// True if field `key`'s row is a gene (fx/settings_schema.h).
bool is_gene(const fx::SettingField& field);

/// True for the emission pattern's rows (emission_rate, burst_count, burst_interval: one gene,
/// fx::kEmissionPattern).
bool in_emission_pattern(const fx::SettingField& field);

/// `effect` with the `part` fields of `values` and its own others; its genome is refitted (new
/// inputs weighted from `rng`) when the input set changes. nullopt with *error when the result
/// is invalid (a range, ttl_max < ttl_min).
std::optional<fx::CheckedEffect> with_settings(const fx::CheckedEffect& effect, const fx::EffectSettings& values,
                                               SettingsPart part, Rng& rng, std::string* error);

/// `genome` fitted to `layout`: the input, bias and output nodes become the layout's, in its
/// order; an input the layout lacks goes with its connections; an output it lacks hands its
/// connections to a new output, in port order (a velocity frame's Vx to the next frame's Vr);
/// a new input is connected to every output, and a new output with none to take over from to
/// every input and the bias, with weights uniform in +-`weight_range` from `rng`. Hidden nodes stay.
neat::Genome fit_to_layout(const neat::Genome& genome, const fx::NetworkLayout& layout,
                           double weight_range, Rng& rng);

}  // namespace neatfx::evo
