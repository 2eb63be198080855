// The designer model (evo/designer_model.h): Plackett-Luce choices and reverse-order rejections
// under a squared-distance utility, fitted by alternating diagonal Newton steps on the target and
// the group weights (each concave with the other fixed).
#include "evo/designer_model.h"

#include <algorithm>
#include <cmath>

namespace neatfx::evo {

namespace {

/// Density is read in quadrants of each histogram: finer cells are mostly noise to a few choices.
constexpr int kQuadrants = 4;
constexpr size_t kDensityFeatures = 2 * kDensityHistograms * kQuadrants;
constexpr size_t kColourFeatures = 2 * 12 + 9;
constexpr size_t kMotionFeatures = 2 * 7;
constexpr size_t kFeatures = kDensityFeatures + kColourFeatures + kMotionFeatures;
constexpr std::array<size_t, kFeatureGroups> kGroupSize = {kDensityFeatures, kColourFeatures, kMotionFeatures};

/// Per-dimension prior strength toward the anchor is kPrior / (features in the group), about one
/// gallery's information, so one choice moves the target a fraction of the way it points.
constexpr double kPrior = 1.0;
/// Each gallery further back counts this much less (the designer's aim drifts).
constexpr double kAgeDiscount = 0.85;
/// The group weights' prior: a gaussian of strength kWeightPrior around kWeightStart, where the
/// fit starts (soft choices at first: a fit started sharp stays at the last pick, since every
/// choice then already looks certain); they stay in [kMinWeight, kMaxWeight].
constexpr double kWeightPrior = 0.5;
constexpr double kWeightStart = 0.3;

constexpr double kMinWeight = 0.02, kMaxWeight = 50.0;
constexpr int kOuterSteps = 12;
/// The recent first picks the model is checked on.
constexpr size_t kTrustChecks = 3;

size_t group_index(size_t k) { return static_cast<size_t>(feature_group(k)); }

/// One gallery in scaled features.
struct Scaled {
    std::vector<std::vector<double>> x;
    const Gallery* g;
    double weight;  ///< the age discount
};

/// Softmax over `set` of sign x (-cost): probabilities into p (indexed like set); returns log-sum-exp.
double softmax(const std::vector<double>& cost, const std::vector<size_t>& set, double sign, std::vector<double>& p) {
    double top = -1e300;
    for (size_t s : set) top = std::max(top, -sign * cost[s]);
    double sum = 0;
    p.assign(set.size(), 0.0);
    for (size_t i = 0; i < set.size(); ++i) sum += p[i] = std::exp(-sign * cost[set[i]] - top);
    for (double& v : p) v /= sum;
    return top + std::log(sum);
}

/// The fit's objective and, when asked, its gradient and diagonal curvature (negative) in t and in w.
struct Fit {
    const std::vector<Scaled>& data;
    std::vector<double> anchor;
    std::array<double, kFeatureGroups> prior{};  ///< per-dimension prior strength of each group

    double cost_of(const std::vector<double>& x, const std::vector<double>& t,
                   const std::array<double, kFeatureGroups>& w) const {
        double c = 0;
        for (size_t k = 0; k < x.size(); ++k) c += w[group_index(k)] * (x[k] - t[k]) * (x[k] - t[k]);
        return c;
    }

    /// Log-posterior at (t, w); gt/ht (per feature) and gw/hw (per group) get its derivatives.
    double eval(const std::vector<double>& t, const std::array<double, kFeatureGroups>& w, std::vector<double>* gt,
                std::vector<double>* ht, std::array<double, kFeatureGroups>* gw, std::array<double, kFeatureGroups>* hw) const {
        double f = 0;
        const size_t n = t.size();
        if (gt) gt->assign(n, 0.0), ht->assign(n, 0.0);
        if (gw) gw->fill(0.0), hw->fill(0.0);
        for (size_t k = 0; k < n; ++k) {
            const double p = prior[group_index(k)];
            f -= p * (t[k] - anchor[k]) * (t[k] - anchor[k]);
            if (gt) (*gt)[k] -= 2 * p * (t[k] - anchor[k]), (*ht)[k] -= 2 * p;
        }
        for (size_t g = 0; g < kFeatureGroups; ++g) {
            f -= kWeightPrior * (w[g] - kWeightStart) * (w[g] - kWeightStart);
            if (gw) (*gw)[g] -= 2 * kWeightPrior * (w[g] - kWeightStart), (*hw)[g] -= 2 * kWeightPrior;
        }
        std::vector<double> p, mean(n), sq(n), e_of;
        for (const Scaled& s : data) {
            const size_t m = s.x.size();
            std::vector<double> cost(m);
            std::vector<std::array<double, kFeatureGroups>> e(m);  // per group squared distance
            for (size_t i = 0; i < m; ++i) {
                e[i].fill(0.0);
                for (size_t k = 0; k < n; ++k) e[i][group_index(k)] += (s.x[i][k] - t[k]) * (s.x[i][k] - t[k]);
                cost[i] = 0;
                for (size_t g = 0; g < kFeatureGroups; ++g) cost[i] += w[g] * e[i][g];
            }
            // A ranking: each pick chosen among those not picked before it (sign +1: low cost
            // likely); then each rejection the worst of those neither picked nor rejected before.
            std::vector<size_t> left(m);
            for (size_t i = 0; i < m; ++i) left[i] = i;
            auto term = [&](size_t chosen, double sign) {
                const double lse = softmax(cost, left, sign, p);
                f += s.weight * (-sign * cost[chosen] - lse);
                if (gt) {
                    std::fill(mean.begin(), mean.end(), 0.0);
                    std::fill(sq.begin(), sq.end(), 0.0);
                    for (size_t i = 0; i < left.size(); ++i)
                        for (size_t k = 0; k < n; ++k) {
                            mean[k] += p[i] * s.x[left[i]][k];
                            sq[k] += p[i] * s.x[left[i]][k] * s.x[left[i]][k];
                        }
                    for (size_t k = 0; k < n; ++k) {
                        const double wg = w[group_index(k)];
                        (*gt)[k] += s.weight * sign * 2 * wg * (s.x[chosen][k] - mean[k]);
                        (*ht)[k] -= s.weight * 4 * wg * wg * std::max(0.0, sq[k] - mean[k] * mean[k]);
                    }
                }
                if (gw) {
                    for (size_t g = 0; g < kFeatureGroups; ++g) {
                        double me = 0, me2 = 0;
                        for (size_t i = 0; i < left.size(); ++i) me += p[i] * e[left[i]][g], me2 += p[i] * e[left[i]][g] * e[left[i]][g];
                        (*gw)[g] += s.weight * sign * (me - e[chosen][g]);
                        (*hw)[g] -= s.weight * std::max(0.0, me2 - me * me);
                    }
                }
                left.erase(std::find(left.begin(), left.end(), chosen));
            };
            for (size_t c : s.g->picked) if (left.size() > 1) term(c, 1.0);
            for (size_t r : s.g->rejected)
                if (left.size() > 1 && std::find(left.begin(), left.end(), r) != left.end()) term(r, -1.0);
        }
        return f;
    }
};

/// Fits (t, w) to `data` from t = anchor, w = 1.
void fit(const Fit& fn, std::vector<double>& t, std::array<double, kFeatureGroups>& w) {
    t = fn.anchor;
    w.fill(kWeightStart);
    std::vector<double> gt, ht, trial;
    std::array<double, kFeatureGroups> gw{}, hw{};
    double f = fn.eval(t, w, &gt, &ht, nullptr, nullptr);
    for (int step = 0; step < kOuterSteps; ++step) {
        // Target: a diagonal Newton step, halved until the objective does not fall.
        trial.resize(t.size());
        for (double a = 1.0; a > 1e-3; a *= 0.5) {
            for (size_t k = 0; k < t.size(); ++k) trial[k] = t[k] + a * gt[k] / std::max(1e-9, -ht[k]);
            const double ft = fn.eval(trial, w, nullptr, nullptr, nullptr, nullptr);
            if (ft >= f) {
                t = trial, f = ft;
                break;
            }
        }
        // Weights: the same in three dimensions, kept in range.
        fn.eval(t, w, nullptr, nullptr, &gw, &hw);
        for (double a = 1.0; a > 1e-3; a *= 0.5) {
            std::array<double, kFeatureGroups> wt{};
            for (size_t g = 0; g < kFeatureGroups; ++g)
                wt[g] = std::clamp(w[g] + a * gw[g] / std::max(1e-9, -hw[g]), kMinWeight, kMaxWeight);
            const double fw = fn.eval(t, wt, nullptr, nullptr, nullptr, nullptr);
            if (fw >= f) {
                w = wt, f = fw;
                break;
            }
        }
        f = fn.eval(t, w, &gt, &ht, nullptr, nullptr);
    }
}

}  // namespace

FeatureGroup feature_group(size_t index) {
    if (index < kDensityFeatures) return FeatureGroup::Density;
    if (index < kDensityFeatures + kColourFeatures) return FeatureGroup::Colour;
    return FeatureGroup::Motion;
}

std::vector<double> model_features(const Descriptor& d) {
    std::vector<double> out;
    out.reserve(kFeatures);
    for (const Snapshot& s : d.at)
        for (const auto& h : s.density) {
            std::array<double, kQuadrants> q{};
            for (int c = 0; c < kGridCells; ++c) {
                const int x = (c % kGridSide) * 2 / kGridSide, y = (c / kGridSide) * 2 / kGridSide;
                q[static_cast<size_t>(y * 2 + x)] += h[static_cast<size_t>(c)];
            }
            out.insert(out.end(), q.begin(), q.end());
        }
    for (const Snapshot& s : d.at) {
        out.insert(out.end(), s.colour.begin(), s.colour.end());
        for (const auto& band : s.colour_by_radius) out.insert(out.end(), band.begin(), band.end());
    }
    for (const auto& band : d.colour_by_age) out.insert(out.end(), band.begin(), band.end());
    for (const Snapshot& s : d.at) {
        const double terms[] = {std::log((s.extent + 0.1) / 0.1) / 2.0, std::log((s.speed + 0.1) / 0.1) / 2.0,
                                s.anisotropy * 1.5, s.radial / 2.0, s.swirl / 2.0, s.rise / 2.0,
                                std::min(s.alive, 1.5f)};
        out.insert(out.end(), std::begin(terms), std::end(terms));
    }
    for (double& v : out) v = std::isfinite(v) ? std::clamp(v, -10.0, 10.0) : 0.0;  // a dud's NaN counts as 0
    return out;
}

std::vector<double> DesignerEstimate::scaled(const Descriptor& d) const {
    std::vector<double> x = model_features(d);
    for (size_t k = 0; k < x.size(); ++k) x[k] /= scale[group_index(k)];
    return x;
}

double DesignerEstimate::cost(std::span<const double> x, std::span<const double> t) const {
    if (t.empty()) t = target;
    double c = 0;
    for (size_t k = 0; k < x.size() && k < t.size(); ++k) c += weight[group_index(k)] * (x[k] - t[k]) * (x[k] - t[k]);
    return c;
}

DesignerEstimate estimate_designer(std::span<const Gallery> history) {
    DesignerEstimate est;
    if (history.size() > kModelHistory) history = history.subspan(history.size() - kModelHistory);
    std::vector<size_t> usable;  // galleries with two or more shown and a valid answer
    for (size_t i = 0; i < history.size(); ++i) {
        const Gallery& g = history[i];
        bool ok = g.shown.size() >= 2 && !g.picked.empty();
        for (size_t c : g.picked) ok = ok && c < g.shown.size();
        for (size_t r : g.rejected) ok = ok && r < g.shown.size();
        if (ok) usable.push_back(i);
    }
    if (usable.empty()) return est;
    // Scales: each group's within-gallery variance (summed over its features) becomes 1; the
    // per-feature variance is the spread of the Thompson draws.
    std::vector<std::vector<std::vector<double>>> raw;
    std::vector<double> var(kFeatures, 0.0);
    for (size_t i : usable) {
        auto& r = raw.emplace_back();
        for (const Descriptor& d : history[i].shown) r.push_back(model_features(d));
        for (size_t k = 0; k < kFeatures; ++k) {
            double m = 0, m2 = 0;
            for (const auto& x : r) m += x[k], m2 += x[k] * x[k];
            m /= static_cast<double>(r.size());
            var[k] += std::max(0.0, m2 / static_cast<double>(r.size()) - m * m) / static_cast<double>(usable.size());
        }
    }
    std::array<double, kFeatureGroups> total{};
    for (size_t k = 0; k < kFeatures; ++k) total[group_index(k)] += var[k];
    for (size_t g = 0; g < kFeatureGroups; ++g) est.scale[g] = std::sqrt(std::max(total[g], 1e-8));
    std::vector<Scaled> data;
    for (size_t u = 0; u < usable.size(); ++u) {
        Scaled s{raw[u], &history[usable[u]], std::pow(kAgeDiscount, static_cast<double>(usable.size() - 1 - u))};
        for (auto& x : s.x)
            for (size_t k = 0; k < kFeatures; ++k) x[k] /= est.scale[group_index(k)];
        data.push_back(std::move(s));
    }
    est.spread.resize(kFeatures);
    for (size_t k = 0; k < kFeatures; ++k) est.spread[k] = std::sqrt(var[k]) / est.scale[group_index(k)];
    std::array<double, kFeatureGroups> prior{};
    for (size_t g = 0; g < kFeatureGroups; ++g) prior[g] = kPrior / static_cast<double>(kGroupSize[g]);

    // The estimate: all galleries, the prior toward the last favourite.
    const Scaled& last = data.back();
    Fit all{data, last.x[last.g->picked[0]], prior};
    fit(all, est.target, est.weight);

    // Trust: each of the last kTrustChecks galleries' first pick, predicted by a fit to the
    // galleries before it (with the prior toward the favourite before it).
    double sum = 0;
    for (size_t u = data.size() > kTrustChecks ? data.size() - kTrustChecks : 1; u < data.size(); ++u) {
        std::vector<Scaled> before(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(u));
        for (size_t b = 0; b < before.size(); ++b)
            before[b].weight = std::pow(kAgeDiscount, static_cast<double>(before.size() - 1 - b));
        const Scaled& prev = before.back();
        Fit f{before, prev.x[prev.g->picked[0]], prior};
        std::vector<double> t;
        std::array<double, kFeatureGroups> w{};
        fit(f, t, w);
        const Scaled& now = data[u];
        std::vector<double> cost;
        std::vector<size_t> all_shown;
        for (size_t i = 0; i < now.x.size(); ++i) cost.push_back(f.cost_of(now.x[i], t, w)), all_shown.push_back(i);
        std::vector<double> p;
        const double lse = softmax(cost, all_shown, 1.0, p);
        sum += -cost[now.g->picked[0]] - lse + std::log(static_cast<double>(now.x.size()));
        ++est.checks;
    }
    est.trust = est.checks ? sum / static_cast<double>(est.checks) : 0.0;
    return est;
}

Listening listen_to(std::span<const Gallery> history) {
    Listening out{estimate_designer(history), {}};
    if (history.size() > kModelHistory) history = history.subspan(history.size() - kModelHistory);
    for (const Gallery& g : history)
        for (size_t r : g.rejected)
            if (r < g.shown.size()) out.rejected.push_back(g.shown[r]);
    return out;
}

}  // namespace neatfx::evo
