// What the session tells the designer model (iec/session.h): the galleries from the root to the
// generation on screen, with what the designer did in each, their descriptors cached.
#include <vector>

#include "evo/designer_model.h"
#include "iec/session.h"

namespace neatfx::iec {

const std::array<evo::Descriptor, kCandidates>& Session::described(int index) const {
    const Generation& g = state_.generations[static_cast<size_t>(index)];
    if (described_.size() < state_.generations.size()) described_.resize(state_.generations.size());
    Described& e = described_[static_cast<size_t>(index)];
    bool same = true;
    for (size_t k = 0; k < kCandidates; ++k) same = same && e.ids[k] == g.candidates[k].lineage.id && !e.ids[k].empty();
    if (!same) {
        auto describe_one = [&](size_t k, size_t) { e.d[k] = evo::describe(g.candidates[k].effect); };
        if (pool_ && pool_->size() > 1) pool_->run(kCandidates, describe_one);
        else for (size_t k = 0; k < kCandidates; ++k) describe_one(k, 0);
        for (size_t k = 0; k < kCandidates; ++k) e.ids[k] = g.candidates[k].lineage.id;
    }
    return e.d;
}

std::vector<evo::Gallery> Session::galleries() const {
    std::vector<int> path;  // the current generation and its ancestors, newest first
    for (int i = state_.current; i >= 0 && path.size() < evo::kModelHistory; i = generation(i).parent) path.push_back(i);
    std::vector<evo::Gallery> out;
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
        const Generation& g = generation(*it);
        if (g.selection.empty() && g.rejected.empty()) continue;  // nothing the designer said
        const auto& d = described(*it);
        evo::Gallery& gal = out.emplace_back();
        gal.shown.assign(d.begin(), d.end());
        for (int s : g.selection) gal.picked.push_back(static_cast<size_t>(s));
        for (int s : g.rejected) gal.rejected.push_back(static_cast<size_t>(s));
    }
    return out;
}

}  // namespace neatfx::iec
