// The behaviour descriptor: what a short headless run of an effect looks like, as a compact vector
// (density at two scales, colour over space and life, motion), its distance, and a motion-kind
// classifier on top. No GL; deterministic in the seed. Definitions and thresholds:
// docs/architecture.md ("Behaviour descriptor").
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "fx/effect.h"

namespace neatfx::evo {

/// What the motion of an effect looks like, as a designer would name it.
enum class MotionKind : uint8_t { Blob, Jet, Burst, Swirl, Fountain, Ring, Drift };
inline constexpr int kMotionKindCount = 7;
std::string_view motion_kind_name(MotionKind kind);

struct DescriptorOptions {
    uint32_t max_elements = 240;              ///< the run is thinned to at most this many live elements
    std::array<double, 2> times = {1.0, 2.5};  ///< seconds of the two snapshots
    uint64_t seed = 1;                        ///< the System's seed
};

inline constexpr int kGridSide = 4;                              ///< cells per side of a view
inline constexpr int kGridCells = kGridSide * kGridSide;
inline constexpr int kDensityHistograms = 4;                     ///< side and top view, at 2 scales
inline constexpr std::array<float, 2> kGridHalfExtent = {1.5f, 5.0f};  ///< units from the centre

/// The cloud at one time.
struct Snapshot {
    /// Share of the elements in each cell: [side near, side far, top near, top far][cell].
    std::array<std::array<float, kGridCells>, kDensityHistograms> density{};
    std::array<float, 3> colour{};                ///< mean rgb, 0..1
    std::array<std::array<float, 3>, 3> colour_by_radius{};  ///< rgb of the inner, middle, outer third
    float alive = 0.0f;       ///< live elements / max_elements
    float brightness = 0.0f;  ///< mean of max(r, g, b) x alpha over the elements: how much it shows
    /// Lit share of a view framed on the cloud (2 x extent across, at least 1 unit): the full
    /// effect's drawn points x brightness x size^2 over that area. Below ~0.01 a cell looks empty.
    float coverage = 0.0f;
    float extent = 0.0f;      ///< RMS distance from the centroid, units
    float anisotropy = 0.0f;  ///< share of the spatial variance along the main axis, 1/3..1
    float planarity = 0.0f;   ///< share of the variance along the thinnest axis, 0..1/3
    float speed = 0.0f;       ///< mean speed, units/s (with S)
    float radial = 0.0f;      ///< mean cosine between velocity and the direction from the centre
    float swirl = 0.0f;       ///< mean signed tangential share of velocity around the y axis
    float rise = 0.0f;        ///< mean vertical velocity / (speed + 0.1)
    float ring_spread = 1.0f; ///< coefficient of variation of the in-plane radius (small: a ring)
    float ring_radius = 0.0f; ///< mean in-plane radius, units
};

struct Descriptor {
    std::array<Snapshot, 2> at{};
    std::array<std::array<float, 3>, 3> colour_by_age{};  ///< rgb of young, middle, old elements
    float colour_change = 0.0f;  ///< |rgb(old) - rgb(young)|, 0..sqrt 3
    float rise_young = 0.0f;     ///< mean vertical velocity of elements in the first third of life
    float rise_old = 0.0f;       ///< ... and in the last third, units/s
    float pop = 0.0f;            ///< share of elements near death still at >= 90% of full visibility
    bool finite = true;          ///< every value of the run was finite
};

/// `effect` thinned so a run of it holds at most `cap` live elements (rates, bursts and the budget
/// scaled alike; beams: fewer beams); `scale` gets the full effect's elements per element of the
/// thinned run. The descriptor and the framing run (render/framing.h) use it.
fx::CheckedEffect thinned_effect(const fx::CheckedEffect& effect, uint32_t cap, double* scale);

/// Runs `effect` headless (thinned to options.max_elements) and describes it at options.times.
/// About 0.3 ms on one core for a default effect.
Descriptor describe(const fx::CheckedEffect& effect, const DescriptorOptions& options = {});

/// A distance between two descriptors: density (L1 of the histograms), colour and motion,
/// each group scaled to about 0..1; 0 for equal descriptors.
double descriptor_distance(const Descriptor& a, const Descriptor& b);

/// The motion kind of the cloud at the later snapshot (thresholds in docs/architecture.md).
MotionKind classify(const Descriptor& d);

}  // namespace neatfx::evo
