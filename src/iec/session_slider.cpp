// Session::slider (iec/session.h): the slider gallery, nine points on the line in genome space
// between two candidates of the generation on screen (evo::blend), entered as one new generation.
#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "evo/breed.h"
#include "iec/session.h"

namespace neatfx::iec {

std::optional<std::pair<int, int>> Session::slider_ends() const {
    const std::vector<int>& sel = cur().selection;
    if (sel.size() > 1) return std::pair{sel[0], sel[1]};
    if (sel.size() == 1 && sel[0] != 0) return std::pair{0, sel[0]};
    return std::nullopt;
}

std::string Session::slider(int from, int to) {
    for (int s : {from, to})
        if (s < 0 || s >= kCandidates) return "no candidate " + std::to_string(s + 1) + " (the nine are 1..9)";
    if (from == to) return "a slider needs two different candidates";
    for (int s : {from, to})
        if (std::find(cur().rejected.begin(), cur().rejected.end(), s) != cur().rejected.end())
            return "candidate " + std::to_string(s + 1) + " is rejected: take it back first";
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    const evo::EffectAsset& a = cur().candidates[static_cast<size_t>(from)];
    const evo::EffectAsset& b = cur().candidates[static_cast<size_t>(to)];
    Generation g;
    g.parent = state_.current;
    g.origin = Origin::Offspring;
    g.bred_from = {from, to};
    g.source = "slider from " + std::to_string(from + 1) + " to " + std::to_string(to + 1);
    g.pins = cur().pins;
    Rng rng = state_.rng;  // taken only if the gallery is made
    const uint64_t seed = rng.next();
    g.candidates.front() = a;
    g.candidates.back() = b;
    if (std::string err = caught([&] {
            for (size_t k = 1; k + 1 < g.candidates.size(); ++k)
                g.candidates[k] = evo::blend(a, b, static_cast<double>(k) / (kCandidates - 1), seed + k);
        });
        !err.empty())
        return err;
    state_.rng = rng;
    push_generation(std::move(g));
    return "";
}

}  // namespace neatfx::iec
