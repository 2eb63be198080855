// The variety benchmark (research/variety.h).
#include "research/variety.h"

#include <chrono>
#include <set>
#include <vector>

#include "evo/reset.h"
#include "evo/variation.h"

namespace neatfx::research {

VarietyFigures measure_variety(fx::EffectClass cls, const VarietyOptions& o) {
    VarietyFigures f;
    f.cls = cls;
    double describe_s = 0, pair_sum = 0;
    int pairs = 0;
    for (int r = 0; r < o.resets; ++r) {
        // The editor's reset (iec::Session::reset): a pool of random candidates, duds out, spread.
        const std::vector<evo::EffectAsset> nine = o.plain
            ? [&] { Rng rng(o.seed + static_cast<uint64_t>(r)); return evo::reset_candidates(cls, fx::default_settings(cls), {}, 9, rng); }()
            : evo::diverse_reset(cls, fx::default_settings(cls), evo::BreedSettings{}, 9, {}, o.seed + static_cast<uint64_t>(r), o.pool);
        std::vector<evo::Descriptor> d;
        std::set<evo::MotionKind> kinds;
        for (const auto& c : nine) {
            const auto t0 = std::chrono::steady_clock::now();
            d.push_back(evo::describe(c.effect));
            describe_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const evo::MotionKind k = evo::classify(d.back());
            kinds.insert(k);
            f.kind_share[static_cast<size_t>(k)] += 1;
            f.straight_jets += d.back().at.back().anisotropy > 0.85f ? 1 : 0;
            f.colour_over_life += d.back().colour_change > 0.1f ? 1 : 0;
            f.popping += d.back().pop;
            ++f.candidates;
        }
        f.kinds_per_reset += static_cast<double>(kinds.size());
        for (size_t a = 0; a < d.size(); ++a)
            for (size_t b = a + 1; b < d.size(); ++b, ++pairs) pair_sum += evo::descriptor_distance(d[a], d[b]);
    }
    const double n = std::max(1, f.candidates);
    for (double& s : f.kind_share) s /= n;
    f.blobs = f.kind_share[static_cast<size_t>(evo::MotionKind::Blob)];
    f.straight_jets /= n;
    f.colour_over_life /= n;
    f.popping /= n;
    f.kinds_per_reset /= std::max(1, o.resets);
    f.pairwise_distance = pairs ? pair_sum / pairs : 0.0;
    f.describe_ms = 1e3 * describe_s / n;
    return f;
}

}  // namespace neatfx::research
