// Session::evolve_toward (iec/session.h): the nine evolved automatically toward a chosen effect
// by a simulated designer who always picks the candidate closest to it.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "evo/descriptor.h"
#include "evo/variation.h"
#include "iec/session.h"

namespace neatfx::iec {

namespace {

/// The slot whose behaviour is closest to `target`, and its distance.
std::pair<int, double> closest_slot(const std::array<evo::EffectAsset, kCandidates>& nine,
                                    const evo::Descriptor& target) {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kCandidates; ++k) {
        const double d = evo::descriptor_distance(evo::describe(nine[static_cast<size_t>(k)].effect), target);
        if (d < best_d) best_d = d, best = k;
    }
    return {best, best_d};
}

}  // namespace

std::string Session::evolve_toward(const fx::CheckedEffect& target, int generations, const std::string& name,
                                   std::vector<double>* closest) {
    if (generations < 1 || generations > kMaxEvolveGenerations)
        return "generations: must be 1.." + std::to_string(kMaxEvolveGenerations) + ", got " + std::to_string(generations);
    if (state_.generations.size() + static_cast<size_t>(generations) + 1 > kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    // Breeding or describing may fail (evo/ throws): the run is then undone, and says why.
    const size_t start_size = state_.generations.size();
    const fx::EffectClass start_cls = state_.cls;
    const std::vector<int> start_selection = cur().selection;
    int from = state_.current;
    const std::string err = caught([&] { from = evolve_run(target, generations, name, closest); });
    if (!err.empty()) {
        state_.generations.resize(start_size);
        state_.cls = start_cls;
        cur().selection = start_selection;
        if (closest) closest->clear();
        return err;
    }
    move_to(from);
    return "";
}

int Session::evolve_run(const fx::CheckedEffect& target, int generations, const std::string& name,
                        std::vector<double>* closest) {
    const evo::Descriptor want = evo::describe(target);
    const std::string label = "toward " + clean_text(name.empty() ? "the target" : name, kMaxSourceBytes - 7);
    if (closest) closest->clear();
    int from = state_.current;
    std::array<evo::EffectAsset, kCandidates> nine = cur().candidates;
    std::vector<int> picks;  // the slot picked in each generation of the run, the start's included
    if (nine[0].effect->cls != target->cls) {  // another class: a reset of the target's first
        Generation g;
        g.origin = Origin::Random;
        const fx::EffectClass cls = target->cls;
        std::vector<evo::EffectAsset> fresh =
            evo::editor_reset(cls, fx::default_settings(cls), state_.evolution, kCandidates, state_.rng.next(), pool_);
        std::move(fresh.begin(), fresh.end(), g.candidates.begin());
        nine = g.candidates;
        state_.cls = cls;
        state_.generations.push_back(std::move(g));
        from = static_cast<int>(state_.generations.size()) - 1;
    }
    for (int k = 0; k < generations; ++k) {
        const auto [slot, distance] = closest_slot(nine, want);
        state_.generations[static_cast<size_t>(from)].selection = {slot};
        Generation g;
        g.parent = from;
        g.origin = Origin::Offspring;
        g.bred_from = {slot};
        g.source = label;
        g.pins = state_.generations[static_cast<size_t>(from)].pins;  // none after a reset of another class
        g.candidates = breed(std::span<const evo::EffectAsset>(&nine[static_cast<size_t>(slot)], 1), /*keep_first=*/true,
                             Steer::AsSet, g.pins);
        nine = g.candidates;
        state_.generations.push_back(std::move(g));
        from = static_cast<int>(state_.generations.size()) - 1;
        if (closest) closest->push_back(distance);
    }
    // Handed back with the closest selected; one undo step returns to where the run started.
    const auto [slot, distance] = closest_slot(nine, want);
    state_.generations[static_cast<size_t>(from)].selection = {slot};
    if (closest) closest->push_back(distance);
    return from;
}

}  // namespace neatfx::iec
