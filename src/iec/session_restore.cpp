// Checks of session state and settings: validate_evolution and Session::restore
// (iec/session.h), kept apart from the actions in session.cpp.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fx/effect.h"
#include "fx/layout.h"
#include "iec/session.h"

namespace neatfx::iec {

namespace {

std::string at(const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

bool same_layout(const fx::Effect& a, const fx::Effect& b) {
    if (a.cls != b.cls) return false;
    const fx::NetworkLayout la = fx::effect_layout(a), lb = fx::effect_layout(b);
    return la.inputs == lb.inputs && la.outputs == lb.outputs;
}

std::string check_slots(const std::vector<int>& slots, const std::string& where) {
    std::array<bool, kCandidates> seen{};
    for (size_t k = 0; k < slots.size(); ++k) {
        const int s = slots[k];
        if (s < 0 || s >= kCandidates) return at(where.c_str(), k) + ": slot " + std::to_string(s) + " is not 0..8";
        if (seen[static_cast<size_t>(s)]) return at(where.c_str(), k) + ": slot " + std::to_string(s) + " twice";
        seen[static_cast<size_t>(s)] = true;
    }
    return "";
}

}  // namespace

std::string validate_evolution(const EvolutionSettings& e) {
    const neat::MutationSettings& m = e.mutation;
    const auto bad = [](double v, double lo, double hi) { return !(v >= lo && v <= hi); };
    const std::pair<const char*, double> probs[] = {
        {"weight_mutate_prob", m.weight_mutate_prob},   {"weight_perturb_prob", m.weight_perturb_prob},
        {"add_connection_prob", m.add_connection_prob}, {"add_node_prob", m.add_node_prob},
        {"toggle_enable_prob", m.toggle_enable_prob},   {"activation_change_prob", m.activation_change_prob},
        {"node_activation_prob", m.node_activation_prob}};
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
    if (bad(e.strength, 0.0, 100.0)) return "evolution.strength: must be in [0, 100]";
    if (bad(e.refine_power, 0.0, 100.0)) return "evolution.refine_power: must be in [0, 100]";
    return "";
}

// --- restore -------------------------------------------------------------------------------------

std::string Session::restore(SessionState st) {
    if (static_cast<int>(st.cls) >= fx::kEffectClassCount) return "class: unknown class";
    if (std::string err = fx::validate_settings(st.settings); !err.empty()) return "settings." + err;
    if (std::string err = validate_evolution(st.evolution); !err.empty()) return err;
    const size_t n = st.generations.size();
    if (n == 0) return "generations: a session holds at least one generation";
    if (n > kMaxGenerations) return "generations: more than " + std::to_string(kMaxGenerations);
    const neat::InnovationHistory& h = st.history;
    for (size_t i = 0; i < n; ++i) {
        const Generation& g = st.generations[i];
        const std::string w = at("generations", i);
        if (g.parent < -1 || g.parent >= static_cast<int>(i))
            return w + ".parent: " + std::to_string(g.parent) + " is not -1 or an earlier generation";
        if ((g.origin == Origin::Offspring) != (g.parent >= 0))
            return w + ".parent: offspring have a parent generation, random and seed roots do not";
        if (g.origin == Origin::Offspring && g.bred_from.empty()) return w + ".bred_from: empty";
        if (g.origin != Origin::Offspring && !g.bred_from.empty()) return w + ".bred_from: only offspring have one";
        if (std::string err = check_slots(g.bred_from, w + ".bred_from"); !err.empty()) return err;
        if (std::string err = check_slots(g.selection, w + ".selection"); !err.empty()) return err;
        if (g.source.size() > kMaxSourceBytes) return w + ".source: longer than " + std::to_string(kMaxSourceBytes) + " bytes";
        for (size_t k = 0; k < g.candidates.size(); ++k) {
            const fx::Effect& e = g.candidates[k].effect;
            const std::string wc = w + "." + at("candidates", k);
            if (std::string err = fx::check_effect(e); !err.empty()) return wc + "." + err;
            if (neat::has_cycle(e.genome)) return wc + ".genome: has a cycle";
            if (!same_layout(e, g.candidates[0].effect))
                return wc + ": class or network layout differs from candidates[0]";
            for (const auto& node : e.genome.nodes)
                if (node.id >= h.next_node_id)
                    return "history.next_node_id: " + std::to_string(h.next_node_id) +
                           " is not above node " + std::to_string(node.id) + " of " + wc;
            for (const auto& c : e.genome.connections)
                if (c.innovation >= h.next_innovation)
                    return "history.next_innovation: " + std::to_string(h.next_innovation) +
                           " is not above innovation " + std::to_string(c.innovation) + " of " + wc;
        }
    }
    for (const auto& [pair, inno] : h.connections)
        if (inno >= h.next_innovation) return "history.connections: innovation " + std::to_string(inno) + " not below next_innovation";
    for (const auto& [split, m] : h.splits)
        if (m.node >= h.next_node_id || m.in_to_new >= h.next_innovation || m.new_to_out >= h.next_innovation)
            return "history.splits: marking of split " + std::to_string(split) + " not below the counters";
    if (st.current < 0 || static_cast<size_t>(st.current) >= n)
        return "current: " + std::to_string(st.current) + " is not a generation index";
    for (const auto* stack : {&st.undo, &st.redo}) {
        const char* name = stack == &st.undo ? "undo" : "redo";
        if (stack->size() > kMaxUndo) return std::string(name) + ": more than " + std::to_string(kMaxUndo) + " entries";
        for (size_t k = 0; k < stack->size(); ++k)
            if ((*stack)[k] < 0 || static_cast<size_t>((*stack)[k]) >= n)
                return at(name, k) + ": " + std::to_string((*stack)[k]) + " is not a generation index";
    }
    if ((st.rng.s[0] | st.rng.s[1] | st.rng.s[2] | st.rng.s[3]) == 0) return "rng: the all-zero state is not allowed";
    state_ = std::move(st);
    changed();
    mark_saved();
    return "";
}

}  // namespace neatfx::iec
