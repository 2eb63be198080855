// Settings genes (evo/genes.h).
#include "evo/genes.h"

#include <algorithm>
#include <cmath>

#include "fx/settings_schema.h"
#include "neat/markings.h"

namespace neatfx::evo {

namespace {

/// A setting that changes the network's ports (fx/layout.h): the extra inputs and outputs and
/// the velocity frame (whose outputs are Vr, Vs, ... instead of the paper's Vx Vy Vz).
bool is_layout_option(const fx::SettingField& f) {
    return f.key.rfind("input_", 0) == 0 || f.key.rfind("output_", 0) == 0 || f.key == "velocity_frame";
}

/// A gene that a reset or mutation may touch for this class.
bool touches(const fx::SettingField& f, fx::EffectClass cls, bool paper_layouts) {
    return f.gene.gene && f.applies_to(cls) && !(paper_layouts && is_layout_option(f));
}

double draw_number(const fx::SettingField& f, const fx::GeneSpec& g, Rng& rng) {
    if (g.log_scale) {
        const double lo = std::log(std::max(g.reset_lo, 1e-6)), hi = std::log(std::max(g.reset_hi, 1e-6));
        return std::exp(rng.uniform(lo, hi));
    }
    (void)f;
    return rng.uniform(g.reset_lo, g.reset_hi);
}

/// ttl_max >= ttl_min after independent draws or steps.
void keep_consistent(fx::EffectSettings& s) {
    if (s.ttl_max < s.ttl_min) std::swap(s.ttl_max, s.ttl_min);
}

/// The emission pattern's rows (fx::EmissionPattern).
struct PatternRows {
    const fx::SettingField& rate = *fx::find_setting("emission_rate");
    const fx::SettingField& count = *fx::find_setting("burst_count");
    const fx::SettingField& interval = *fx::find_setting("burst_interval");
};
const PatternRows& pattern_rows() {
    static const PatternRows rows;
    return rows;
}

bool bursts(const fx::EffectSettings& s) { return s.burst_count > 0; }

/// True if row `f` means nothing in the pattern `s` has (a stream's burst size, bursts' rate).
bool idle_in_pattern(const fx::SettingField& f, const fx::EffectSettings& s) {
    const PatternRows& p = pattern_rows();
    if (&f == &p.rate) return bursts(s);
    return (&f == &p.count || &f == &p.interval) && !bursts(s);
}

/// A new pattern: bursts of a share of the budget every second or two, or a stream.
void draw_pattern(fx::EffectSettings& s, bool with_bursts, Rng& rng) {
    const PatternRows& p = pattern_rows();
    if (with_bursts) {
        const double share = draw_number(p.count, p.count.gene, rng);
        s.burst_count = std::max<uint32_t>(1, static_cast<uint32_t>(s.max_particles * share));
        s.burst_interval = static_cast<float>(draw_number(p.interval, p.interval.gene, rng));
        s.emission_rate = 0.0f;
    } else {
        s.burst_count = 0;
        s.burst_interval = 0.0f;
        s.emission_rate = static_cast<float>(draw_number(p.rate, p.rate.gene, rng));
    }
}

}  // namespace

void draw_genes(fx::EffectSettings& s, fx::EffectClass cls, bool paper_layouts, Rng& rng) {
    const size_t c = static_cast<size_t>(cls);
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (!touches(f, cls, paper_layouts) || &f == &pattern_rows().count || &f == &pattern_rows().interval)
            continue;
        const fx::GeneSpec& g = f.gene;
        switch (f.type) {
            case fx::FieldType::Count:
            case fx::FieldType::Number:
                fx::set_field_value(s, f, rng.chance(g.keep_default) ? f.defaults[c] : draw_number(f, g, rng));
                break;
            case fx::FieldType::Flag: fx::set_field_value(s, f, rng.chance(g.reset_hi) ? 1.0 : 0.0); break;
            case fx::FieldType::Choice: {
                const auto lo = static_cast<uint64_t>(g.reset_lo), hi = static_cast<uint64_t>(g.reset_hi);
                fx::set_field_value(s, f, static_cast<double>(lo + rng.below(hi - lo + 1)));
                break;
            }
            case fx::FieldType::Text: break;
        }
    }
    // Particles born at one point of a fixed velocity field all follow one path: a point spawn
    // (or a line) gets the per-particle random input, so its particles fan out.
    if (!paper_layouts && (s.shape == fx::Shape::Point || s.shape == fx::Shape::Line)) s.input_random = true;
    if (pattern_rows().count.applies_to(cls) && rng.chance(fx::kEmissionPattern.bursts)) draw_pattern(s, true, rng);
    else if (pattern_rows().count.applies_to(cls)) s.burst_count = 0, s.burst_interval = 0.0f;
    keep_consistent(s);
}

fx::EffectSettings blend_genes(std::span<const fx::EffectSettings* const> parts, std::span<const double> weights,
                               fx::EffectClass cls) {
    size_t near = 0;
    for (size_t i = 1; i < parts.size(); ++i)
        if (weights[i] >= weights[near]) near = i;
    fx::EffectSettings s = *parts[near];
    bool same_pattern = true;
    for (const fx::EffectSettings* p : parts) same_pattern = same_pattern && bursts(*p) == bursts(*parts[0]);
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (!touches(f, cls, false) || (f.type != fx::FieldType::Number && f.type != fx::FieldType::Count)) continue;
        if (in_emission_pattern(f) && (!same_pattern || idle_in_pattern(f, s))) continue;
        double v = 0.0, log_v = 0.0;
        bool positive = f.gene.log_scale;
        for (size_t i = 0; i < parts.size(); ++i) {
            const double x = fx::field_value(*parts[i], f);
            v += weights[i] * x;
            positive = positive && x > 0.0;
            if (positive) log_v += weights[i] * std::log(x);
        }
        if (positive) v = std::exp(log_v);
        fx::set_field_value(s, f, std::clamp(f.type == fx::FieldType::Count ? std::round(v) : v, f.lo, f.hi));
    }
    keep_consistent(s);
    return s;
}

bool mutate_genes(fx::EffectSettings& s, fx::EffectClass cls, double strength, bool paper_layouts, Rng& rng) {
    const fx::EffectSettings before_all = s;
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (!touches(f, cls, paper_layouts) || idle_in_pattern(f, s) ||
            !rng.chance(std::min(1.0, f.gene.rate * strength)))
            continue;
        const fx::GeneSpec& g = f.gene;
        const double before = fx::field_value(s, f);
        double v = before;
        switch (f.type) {
            case fx::FieldType::Count:
            case fx::FieldType::Number:
                if (g.log_scale) v = std::max(before, 1e-6) * std::exp(rng.normal() * g.step * strength);
                else v = before + rng.normal() * g.step * strength;
                v = std::clamp(v, f.lo, f.hi);
                break;
            case fx::FieldType::Flag: v = before != 0.0 ? 0.0 : 1.0; break;
            case fx::FieldType::Choice: {
                const auto lo = static_cast<uint64_t>(g.reset_lo), hi = static_cast<uint64_t>(g.reset_hi);
                v = static_cast<double>(lo + rng.below(hi - lo + 1));
                break;
            }
            case fx::FieldType::Text: break;
        }
        fx::set_field_value(s, f, v);
    }
    if (pattern_rows().count.applies_to(cls)) {
        // Stepping keeps bursts bursts (at least one particle); the switch draws the other pattern.
        if (bursts(before_all)) s.burst_count = std::max<uint32_t>(1, s.burst_count);
        if (rng.chance(std::min(1.0, fx::kEmissionPattern.rate * strength))) draw_pattern(s, !bursts(s), rng);
    }
    keep_consistent(s);
    return s != before_all;
}

bool is_gene(const fx::SettingField& field) { return field.gene.gene; }

bool in_emission_pattern(const fx::SettingField& field) {
    const PatternRows& p = pattern_rows();
    return &field == &p.rate || &field == &p.count || &field == &p.interval;
}

std::optional<fx::CheckedEffect> with_settings(const fx::CheckedEffect& effect, const fx::EffectSettings& values,
                                               SettingsPart part, Rng& rng, std::string* error) {
    fx::Effect e = effect.edit();
    const fx::NetworkLayout before = fx::effect_layout(e);
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (is_gene(f) != (part == SettingsPart::Genes)) continue;
        if (f.type == fx::FieldType::Text) e.settings.*f.text = values.*f.text;
        else fx::set_field_value(e.settings, f, fx::field_value(values, f));
    }
    const fx::NetworkLayout after = fx::effect_layout(e);
    if (after.inputs != before.inputs || after.outputs != before.outputs)
        e.genome = fit_to_layout(e.genome, after, 1.0, rng);
    return fx::CheckedEffect::check(std::move(e), error);
}

neat::Genome fit_to_layout(const neat::Genome& genome, const fx::NetworkLayout& layout,
                           double weight_range, Rng& rng) {
    const neat::MinimalLayout want = layout.minimal();
    const neat::NodeId bias = neat::io_node_id(neat::NodeKind::Bias, "bias");
    neat::Genome out;
    out.hidden_activation = genome.hidden_activation;
    out.output_activation = genome.output_activation;
    out.per_node_activation = genome.per_node_activation;
    auto activation_of = [&](neat::NodeId id, neat::Activation fallback) {
        const int i = genome.node_index(id);
        return i >= 0 ? genome.nodes[static_cast<size_t>(i)].activation : fallback;
    };
    std::vector<neat::NodeId> fresh_inputs;
    for (const neat::NodeId id : want.inputs) {
        if (genome.node_index(id) < 0) fresh_inputs.push_back(id);
        out.add_node({id, neat::NodeKind::Input, activation_of(id, genome.hidden_activation)});
    }
    out.add_node({bias, neat::NodeKind::Bias, activation_of(bias, genome.hidden_activation)});
    for (const neat::NodeId id : want.outputs)
        out.add_node({id, neat::NodeKind::Output, activation_of(id, genome.output_activation)});
    for (const auto& n : genome.nodes)
        if (n.kind == neat::NodeKind::Hidden) out.add_node(n);
    // An output that goes (a velocity frame's Vx, say) hands its edges to an output that comes
    // (the new frame's Vr), in port order, so the network behind it is kept.
    std::vector<neat::NodeId> gone, fresh_outputs;
    for (const auto& n : genome.nodes)
        if (n.kind == neat::NodeKind::Output && out.node_index(n.id) < 0) gone.push_back(n.id);
    for (const neat::NodeId id : want.outputs)
        if (genome.node_index(id) < 0) fresh_outputs.push_back(id);
    auto renamed = [&](neat::NodeId id) {
        for (size_t k = 0; k < gone.size() && k < fresh_outputs.size(); ++k)
            if (gone[k] == id) return fresh_outputs[k];
        return id;
    };
    for (const auto& c : genome.connections) {
        neat::ConnectionGene d = c;
        d.out = renamed(c.out);
        d.innovation = neat::connection_innovation(d.in, d.out);
        const bool in_ok = out.node_index(d.in) >= 0, out_ok = out.node_index(d.out) >= 0;
        if (in_ok && out_ok && out.connection_index(d.innovation) < 0) out.add_connection(d);
    }
    for (const neat::NodeId in : fresh_inputs)
        for (const neat::NodeId o : want.outputs)
            if (out.connection_index(neat::connection_innovation(in, o)) < 0)
                out.add_connection({neat::connection_innovation(in, o), in, o, rng.uniform(-weight_range, weight_range), true});
    // An output that comes with none to take over from starts minimal: every input and the bias.
    for (size_t k = gone.size(); k < fresh_outputs.size(); ++k) {
        std::vector<neat::NodeId> sources = want.inputs;
        sources.push_back(bias);
        for (const neat::NodeId in : sources)
            if (out.connection_index(neat::connection_innovation(in, fresh_outputs[k])) < 0)
                out.add_connection({neat::connection_innovation(in, fresh_outputs[k]), in, fresh_outputs[k],
                                    rng.uniform(-weight_range, weight_range), true});
    }
    return out;
}

}  // namespace neatfx::evo
