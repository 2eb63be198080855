// Session::evolve_toward and enter_search (iec/session.h): the nine a search toward a chosen
// effect hands back (search/target_search.h), entered as one branch of the tree.
#include <string>
#include <utility>

#include "iec/session.h"

namespace neatfx::iec {

search::SearchOptions Session::toward_options(size_t evaluations, double seconds, fx::EffectClass target_cls) const {
    search::SearchOptions o;
    if (target_cls == cur().candidates[0].effect->cls) o.pins = cur().pins;  // a class of its own: none
    Rng peek = state_.rng;  // enter_search takes this draw
    o.seed = peek.next();
    o.evaluations = evaluations;
    o.seconds = seconds;
    return o;
}

std::string Session::enter_search(const search::SearchResult& result, const std::string& name) {
    if (result.cancelled) return "the search was cancelled: nothing changed";
    if (result.candidates.size() < static_cast<size_t>(kCandidates))
        return "the search found only " + std::to_string(result.candidates.size()) +
               " candidates: give it a larger budget";
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    Generation g;
    g.parent = state_.current;
    g.origin = Origin::Search;
    g.source = "toward " + clean_text(name.empty() ? "the target" : name, kMaxSourceBytes - 7);
    for (size_t k = 0; k < g.candidates.size(); ++k) {
        g.candidates[k] = result.candidates[k].asset;
        if (g.candidates[k].effect->cls != g.candidates[0].effect->cls) return "the search's candidates differ in class";
    }
    if (g.candidates[0].effect->cls == cur().candidates[0].effect->cls) g.pins = cur().pins;
    g.selection = {0};  // the closest, to breed from at once
    state_.rng.next();  // the seed toward_options gave
    push_generation(std::move(g));
    return "";
}

std::string Session::evolve_toward(const evo::EffectAsset& target, size_t evaluations, double seconds,
                                   const std::string& name, net::ThreadPool* pool,
                                   const search::SearchProgress& progress, const std::atomic<bool>* cancel) {
    const search::SearchOptions o = toward_options(evaluations, seconds, target.effect->cls);
    if (std::string err = search::validate_search(o); !err.empty()) return "evolve toward: " + err;
    search::SearchResult result;
    // The search may fail (evo/ throws): nothing has changed then, and the message says why.
    if (std::string err = caught([&] { result = search::search_toward(target, o, pool, progress, cancel); });
        !err.empty())
        return err;
    return enter_search(result, name);
}

}  // namespace neatfx::iec
