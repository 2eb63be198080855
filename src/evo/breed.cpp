// The breeding operators (evo/breed.h).
#include "evo/breed.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "evo/genes.h"
#include "neat/crossover.h"
#include "neat/markings.h"

namespace neatfx::evo {

namespace {

/// An id that differs between children of different parents, seeds, classes and genomes.
std::string child_id(uint64_t seed, std::span<const EffectAsset* const> parents,
                     const fx::Effect& child) {
    uint64_t h = seed ^ 0x9E3779B97F4A7C15ull;
    for (const EffectAsset* p : parents) h = neat::text_hash(std::to_string(h) + "|" + p->lineage.id);
    h ^= neat::text_hash(fx::class_name(child.cls));
    Rng rng(h ^ neat::genome_hash(child.genome));
    return new_effect_id(rng);
}

uint64_t next_generation(uint64_t g) { return g == UINT64_MAX ? g : g + 1; }

/// The child asset: `base`'s metadata, the effect checked once (its one check: breeding keeps
/// genomes valid, so a refusal here is a bug and says so), lineage from the parents.
EffectAsset make_child(const EffectAsset& base, fx::Effect effect,
                       std::span<const EffectAsset* const> parents, uint64_t seed) {
    std::string err;
    auto checked = fx::CheckedEffect::check(std::move(effect), &err);
    if (!checked) throw std::logic_error("evo: breeding made an invalid effect (a bug): " + err);
    EffectAsset child{std::move(*checked), base.metadata, {}};
    uint64_t g = 0;
    for (const EffectAsset* p : parents) {
        child.lineage.parents.push_back(p->lineage.id);
        g = std::max(g, p->lineage.generation);
    }
    child.lineage.generation = next_generation(g);
    child.lineage.id = child_id(seed, parents, child.effect.get());
    return child;
}

/// The settings (validate_breed) and the pins, for children of class `cls`.
void require_valid(const BreedSettings& s, fx::EffectClass cls) {
    if (std::string err = validate_breed(s); !err.empty()) throw BreedError(err);
    if (std::string err = check_pins(s.pins, cls); !err.empty()) throw BreedError(err);
}

/// The genome and the settings genes, then the pins (the genome refitted if the network's ports
/// changed). Strength 0 clones; refine changes weights only; both still take the pins.
void mutate_effect(fx::Effect& e, const BreedSettings& s, Rng& rng) {
    const neat::MutationSettings m = effective_mutation(s);
    const bool full = s.strength > 0.0 && !s.refine;
    if (s.strength > 0.0 && s.refine) neat::mutate_weights(e.genome, m, rng);
    const uint64_t before = neat::genome_hash(e.genome);
    const fx::EffectSettings settings_before = e.settings;
    if (full) neat::mutate(e.genome, m, rng);
    const fx::NetworkLayout layout = fx::effect_layout(e);
    if (full) mutate_genes(e.settings, e.cls, s.strength, s.paper_layouts, rng);
    apply_pins(e.settings, s.pins);
    const fx::NetworkLayout next = fx::effect_layout(e);
    if (next.inputs != layout.inputs || next.outputs != layout.outputs)
        e.genome = fit_to_layout(e.genome, next, 1.0, rng);
    if (full && e.settings == settings_before && neat::genome_hash(e.genome) == before)
        neat::mutate_weights(e.genome, m, rng);
}

void require_same_class(const EffectAsset& a, const EffectAsset& b) {
    const fx::Effect& ea = a.effect.get();
    const fx::Effect& eb = b.effect.get();
    if (ea.cls != eb.cls)
        throw BreedError("cross: a is " + std::string(fx::class_name(ea.cls)) + ", b is " +
                         std::string(fx::class_name(eb.cls)) +
                         "; only effects of one class can be crossed");
}

/// The crossover of the two genomes, fitted to a's layout.
neat::Genome cross_genomes(const EffectAsset& a, const EffectAsset& b, Rng& rng) {
    require_same_class(a, b);
    neat::CrossoverSettings cs;
    cs.feed_forward = true;
    const neat::Genome child = neat::crossover(a.effect->genome, 0.0, b.effect->genome, 0.0, cs, rng);
    return fit_to_layout(child, fx::effect_layout(a.effect.get()), 1.0, rng);
}

std::string at(const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

}  // namespace

const double kOutputActivationRate = 0.05;

neat::MutationSettings default_mutation() {
    neat::MutationSettings m;
    m.add_node_prob = 0.1;
    m.add_connection_prob = 0.15;
    m.activation_change_prob = 0.05;
    m.output_activation_prob = kOutputActivationRate;
    return m;
}

std::string validate_breed(const BreedSettings& e) {
    const neat::MutationSettings& m = e.mutation;
    const auto bad = [](double v, double lo, double hi) { return !(v >= lo && v <= hi); };
    const std::pair<const char*, double> probs[] = {
        {"weight_mutate_prob", m.weight_mutate_prob},   {"weight_perturb_prob", m.weight_perturb_prob},
        {"add_connection_prob", m.add_connection_prob}, {"add_node_prob", m.add_node_prob},
        {"toggle_enable_prob", m.toggle_enable_prob},   {"activation_change_prob", m.activation_change_prob},
        {"node_activation_prob", m.node_activation_prob}, {"output_activation_prob", m.output_activation_prob}};
    for (const auto& [name, v] : probs)
        if (bad(v, 0.0, 1.0)) return std::string("evolution.") + name + ": must be a probability in [0, 1]";
    if (bad(m.weight_perturb_power, 0.0, 100.0)) return "evolution.weight_perturb_power: must be in [0, 100]";
    if (bad(m.weight_replace_range, 0.0, 1000.0)) return "evolution.weight_replace_range: must be in [0, 1000]";
    if (bad(m.weight_limit, 0.0, 1000.0) || m.weight_limit == 0.0)
        return "evolution.weight_limit: must be in (0, 1000]";
    if (m.add_connection_tries < 1 || m.add_connection_tries > 1000)
        return "evolution.add_connection_tries: must be in [1, 1000]";
    std::array<bool, neat::kActivationCount> seen{};
    for (size_t i = 0; i < m.allowed_activations.size(); ++i) {
        const auto a = static_cast<size_t>(m.allowed_activations[i]);
        if (a >= seen.size()) return at("evolution.allowed_activations", i) + ": unknown activation";
        if (seen[a]) return at("evolution.allowed_activations", i) + ": listed twice";
        seen[a] = true;
    }
    if (bad(e.strength, 0.0, kMaxStrength)) return "evolution.strength: must be in [0, 100]";
    if (bad(e.refine_power, 0.0, 100.0)) return "evolution.refine_power: must be in [0, 100]";
    return "";
}

neat::MutationSettings effective_mutation(const BreedSettings& e) {
    neat::MutationSettings m = e.mutation;
    m.feed_forward = true;
    const double s = e.strength;
    if (e.refine) {
        m.weight_mutate_prob = 1.0;
        m.weight_perturb_prob = 1.0;
        m.weight_perturb_power = e.refine_power * s;
        m.add_connection_prob = m.add_node_prob = m.toggle_enable_prob = 0.0;
        m.activation_change_prob = m.node_activation_prob = m.output_activation_prob = 0.0;
        return m;
    }
    for (double* p : {&m.weight_mutate_prob, &m.add_connection_prob, &m.add_node_prob,
                      &m.toggle_enable_prob, &m.activation_change_prob, &m.node_activation_prob,
                      &m.output_activation_prob})
        *p = std::min(1.0, *p * s);
    m.weight_perturb_prob = 1.0 - std::min(1.0, (1.0 - m.weight_perturb_prob) * s);  // replacements
    m.weight_perturb_power *= s;
    return m;
}

EffectAsset mutate(const EffectAsset& parent, const BreedSettings& settings, uint64_t seed) {
    require_valid(settings, parent.effect->cls);
    Rng rng(seed);
    fx::Effect e = parent.effect.edit();
    mutate_effect(e, settings, rng);
    const EffectAsset* parents[] = {&parent};
    return make_child(parent, std::move(e), parents, seed);
}

EffectAsset cross(const EffectAsset& a, const EffectAsset& b, uint64_t seed) {
    Rng rng(seed);
    fx::Effect e = a.effect.edit();
    e.genome = cross_genomes(a, b, rng);
    const EffectAsset* parents[] = {&a, &b};
    return make_child(a, std::move(e), parents, seed);
}

EffectAsset blend(std::span<const EffectAsset* const> parts, std::span<const double> weights, uint64_t seed) {
    if (parts.empty() || parts.size() != weights.size()) throw BreedError("blend: one weight per effect, at least one");
    double sum = 0.0;
    for (double w : weights) {
        if (!(w >= 0.0 && w <= 1.0)) throw BreedError("blend: each weight must be in [0, 1]");
        sum += w;
    }
    if (!(std::abs(sum - 1.0) <= 1e-9)) throw BreedError("blend: the weights must sum to 1");
    for (const EffectAsset* p : parts) require_same_class(*parts[0], *p);
    size_t near = 0;
    for (size_t i = 1; i < parts.size(); ++i)
        if (weights[i] >= weights[near]) near = i;
    fx::Effect e = parts[near]->effect.edit();
    if (weights[near] == 1.0) {
        e = parts[near]->effect.get();  // the part exactly, whatever rounding would do
    } else {
        std::vector<const fx::EffectSettings*> settings;
        for (const EffectAsset* p : parts) settings.push_back(&p->effect->settings);
        e.settings = blend_genes(settings, weights, e.cls);
        for (neat::ConnectionGene& c : e.genome.connections) {
            double w = 0.0, sum_of = 0.0;
            int having = 0;
            for (size_t i = 0; i < parts.size(); ++i) {
                const neat::Genome& g = parts[i]->effect->genome;
                if (const int k = g.connection_index(c.innovation); k >= 0 && weights[i] > 0.0) {
                    w += weights[i] * g.connections[static_cast<size_t>(k)].weight;
                    sum_of += weights[i];
                    ++having;
                }
            }
            if (having > 1) c.weight = w / sum_of;  // one alone (near): kept as it is
        }
    }
    std::vector<const EffectAsset*> from;
    for (size_t i = 0; i < parts.size(); ++i)
        if (weights[i] > 0.0) from.push_back(parts[i]);
    return make_child(*parts[near], std::move(e), from, seed);
}

EffectAsset blend(const EffectAsset& a, const EffectAsset& b, double t, uint64_t seed) {
    if (!(t >= 0.0 && t <= 1.0)) throw BreedError("blend: the share of the way must be in [0, 1]");
    const EffectAsset* parts[] = {&a, &b};
    const double weights[] = {1.0 - t, t};
    return blend(parts, weights, seed);
}

EffectAsset offspring(std::span<const EffectAsset> parents, const BreedSettings& settings,
                      uint64_t seed) {
    if (parents.empty()) throw BreedError("offspring: no parent");
    if (parents.size() == 1) return mutate(parents[0], settings, seed);
    require_valid(settings, parents[0].effect->cls);
    Rng rng(seed);
    const uint64_t ia = rng.below(parents.size());
    uint64_t ib = rng.below(parents.size() - 1);
    if (ib >= ia) ++ib;
    const EffectAsset& a = parents[ia];
    const EffectAsset& b = parents[ib];
    fx::Effect e = a.effect.edit();
    e.genome = cross_genomes(a, b, rng);
    mutate_effect(e, settings, rng);
    const EffectAsset* pair[] = {&a, &b};
    return make_child(a, std::move(e), pair, seed);
}

}  // namespace neatfx::evo
