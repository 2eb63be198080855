// The designer model: from the galleries a designer was shown and what they did with each (picks
// best first, rejections), an estimate of what they are after, a target point in descriptor
// space with learned group weights, fitted by maximum likelihood (docs/architecture.md, "The
// designer model"). Pure and deterministic: no generator is drawn from here.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "evo/descriptor.h"

namespace neatfx::evo {

/// The descriptor's three groups, as descriptor_distance weighs them.
enum class FeatureGroup : uint8_t { Density, Colour, Motion };
inline constexpr size_t kFeatureGroups = 3;

/// The quantities descriptor_distance compares, as one vector (density shares, colours, the
/// motion terms on descriptor_distance's scales), with the group of each entry.
std::vector<double> model_features(const Descriptor& d);
FeatureGroup feature_group(size_t index);

/// One gallery shown and the designer's answer to it.
struct Gallery {
    std::vector<Descriptor> shown;
    std::vector<size_t> picked;    ///< indices into shown, the favourite first
    std::vector<size_t> rejected;  ///< indices into shown, in the order rejected
};

/// The most recent galleries the model reads (older ones are dropped: the designer's aim drifts).
inline constexpr size_t kModelHistory = 12;

/// What the designer is after, as estimated from a history.
struct DesignerEstimate {
    std::vector<double> target;  ///< in scaled feature space (empty: no history with a pick)
    std::vector<double> spread;  ///< per feature, the posterior standard deviation (Laplace)
    std::array<double, kFeatureGroups> weight{1.0, 1.0, 1.0};  ///< learned group weights (beta in them)
    std::array<double, kFeatureGroups> scale{1.0, 1.0, 1.0};   ///< features of group g are divided by it
    /// Mean over the recent picks it was checked on of log(P(pick) x |shown|): above 0, the
    /// model predicted them better than chance. checks: how many picks it was checked on.
    double trust = 0.0;
    size_t checks = 0;

    /// Trusted when it predicted at least two recent first picks better than chance on average.
    bool trusted() const { return checks >= 2 && trust > 0.0; }
    /// Scaled features of a descriptor.
    std::vector<double> scaled(const Descriptor& d) const;
    /// The weighted squared distance of scaled features `x` to `t` (the estimate's by default).
    double cost(std::span<const double> x, std::span<const double> t = {}) const;
};

/// Fits the model to `history` (oldest first; only the last kModelHistory are read) with a prior
/// toward the last gallery's favourite, and checks it on the recent first picks, each predicted
/// by a fit to the galleries before it. Deterministic.
DesignerEstimate estimate_designer(std::span<const Gallery> history);

/// What a new generation listens to: the estimate, and the candidates rejected in the history
/// (none of the nine is bred to lie within its parent's noise floor of one).
struct Listening {
    DesignerEstimate model;
    std::vector<Descriptor> rejected;
};

/// estimate_designer(history) and the rejected of its last kModelHistory galleries.
Listening listen_to(std::span<const Gallery> history);

}  // namespace neatfx::evo
