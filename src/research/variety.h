// The variety benchmark (`neatfx bench variety`): how different the nine of a reset are, per
// class, measured with the behaviour descriptor (evo/descriptor.h) over many resets.
#pragma once

#include <array>
#include <cstdint>

#include "evo/descriptor.h"
#include "net/thread_pool.h"
#include "fx/settings.h"

namespace neatfx::research {

struct VarietyOptions {
    int resets = 100;        ///< resets per class, each of nine candidates
    uint64_t seed = 1;       ///< the first reset's seed; reset r uses seed + r
    bool plain = false;      ///< nine straight from evo::reset_candidates, not the editor's pool
    net::ThreadPool* pool = nullptr;  ///< for the reset's pool
};

struct VarietyFigures {
    fx::EffectClass cls = fx::EffectClass::Generic;
    int candidates = 0;
    double straight_jets = 0;      ///< share with > 85% of the spatial variance on one axis at 2.5 s
    double kinds_per_reset = 0;    ///< mean number of motion kinds among the nine
    std::array<double, evo::kMotionKindCount> kind_share{};  ///< share of each kind
    double blobs = 0;              ///< share of blobs (nothing moves or spreads)
    double pairwise_distance = 0;  ///< mean descriptor distance between two of the nine
    double colour_over_life = 0;   ///< share whose colour changes over life (|old - young| > 0.1)
    double popping = 0;            ///< share of elements near death still at full visibility
    double describe_ms = 0;        ///< mean time of one describe(), ms, one core
};

/// The figures for class `cls` (each reset: the session's default settings for the class).
VarietyFigures measure_variety(fx::EffectClass cls, const VarietyOptions& options);

}  // namespace neatfx::research
