// Breeding operators on effect files: mutate one, cross two (io/effect_ops.h).
#include "io/effect_ops.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "neat/crossover.h"
#include "neat/innovation.h"
#include "neat/mutation.h"

namespace neatfx::io {

namespace {

/// FNV-1a of a string, to mix parent ids into the child's id.
uint64_t hash_text(const std::string& s, uint64_t h = 0xcbf29ce484222325ull) {
    for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

/// An id that differs between children of different parents, seeds, classes and genomes.
std::string child_id(uint64_t seed, const EffectLineage& a, const EffectLineage* b,
                     const fx::Effect& child) {
    uint64_t h = hash_text(a.id, seed ^ 0x9E3779B97F4A7C15ull);
    if (b) h = hash_text("|" + b->id, h);
    h = hash_text(std::string(fx::class_name(child.cls)), h);
    Rng rng(h ^ neat::genome_hash(child.genome));
    return new_effect_id(rng);
}

void require_valid(const EffectFile& f, const char* what) {
    if (std::string err = fx::check_effect(f.effect); !err.empty())
        throw EffectFileError(std::string(what) + ": " + err);
}

uint64_t next_generation(uint64_t g) { return g == UINT64_MAX ? g : g + 1; }

}  // namespace

EffectFile mutate_effect(const EffectFile& parent, uint64_t seed, double strength) {
    if (!std::isfinite(strength) || strength < 0.0)
        throw EffectFileError("mutate: strength must be a finite number >= 0");
    require_valid(parent, "mutate: parent");
    neat::MutationSettings m;
    m.feed_forward = true;
    m.weight_mutate_prob = std::min(1.0, m.weight_mutate_prob * strength);
    m.weight_perturb_power *= strength;
    m.add_connection_prob = std::min(1.0, m.add_connection_prob * strength);
    m.add_node_prob = std::min(1.0, m.add_node_prob * strength);
    m.toggle_enable_prob = std::min(1.0, m.toggle_enable_prob * strength);

    EffectFile child = parent;
    auto history = neat::InnovationHistory::for_layout(fx::effect_layout(parent.effect).minimal());
    history.reserve_above(parent.effect.genome);
    Rng rng(seed);
    if (strength > 0.0) neat::mutate(child.effect.genome, m, history, rng);
    child.lineage.parents = {parent.lineage.id};
    child.lineage.generation = next_generation(parent.lineage.generation);
    child.lineage.id = child_id(seed, parent.lineage, nullptr, child.effect);
    require_valid(child, "mutate: child");  // a bug guard: mutation keeps genomes valid
    return child;
}

EffectFile cross_effects(const EffectFile& a, const EffectFile& b, uint64_t seed) {
    require_valid(a, "cross: a");
    require_valid(b, "cross: b");
    if (a.effect.cls != b.effect.cls)
        throw EffectFileError("cross: a is " + std::string(fx::class_name(a.effect.cls)) + ", b is " +
                              std::string(fx::class_name(b.effect.cls)) +
                              "; only effects of one class can be crossed");
    const fx::NetworkLayout la = fx::effect_layout(a.effect), lb = fx::effect_layout(b.effect);
    if (la.inputs != lb.inputs || la.outputs != lb.outputs)
        throw EffectFileError("cross: the network layouts differ (a has " +
                              std::to_string(la.inputs.size()) + " inputs and " +
                              std::to_string(la.outputs.size()) + " outputs, b has " +
                              std::to_string(lb.inputs.size()) + " and " +
                              std::to_string(lb.outputs.size()) +
                              "): the input/output options must match");
    neat::CrossoverSettings cs;
    cs.feed_forward = true;
    Rng rng(seed);
    EffectFile child = a;
    child.effect.genome = neat::crossover(a.effect.genome, 0.0, b.effect.genome, 0.0, cs, rng);
    child.lineage.parents = {a.lineage.id, b.lineage.id};
    child.lineage.generation =
        next_generation(std::max(a.lineage.generation, b.lineage.generation));
    child.lineage.id = child_id(seed, a.lineage, &b.lineage, child.effect);
    require_valid(child, "cross: child");
    return child;
}

}  // namespace neatfx::io
