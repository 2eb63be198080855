// The slider gallery (iec/session.h): nine points in genome space (evo::blend) on the line
// between two candidates of the generation on screen, on the plane of three, or on the line from
// candidate 1 toward the designer model's aim, entered as one new generation.
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "evo/breed.h"
#include "evo/variation.h"
#include "iec/session.h"

namespace neatfx::iec {

namespace {

/// The plane's grid: cell (row r, column c) of the 3x3 at s = c / 2 along the first edge and t =
/// r / 2 down the second. Its corners are a (0, 0), b (0, 2), c (2, 0) and the midpoint of b and
/// c (2, 2): bilinear over a, b, c and that midpoint, so every cell is a convex blend of the three.
std::array<double, 3> plane_weights(int cell) {
    const double s = (cell % 3) / 2.0, t = (cell / 3) / 2.0;
    return {(1.0 - s) * (1.0 - t), s * (1.0 - t) + 0.5 * s * t, (1.0 - s) * t + 0.5 * s * t};
}

}  // namespace

std::vector<int> Session::slider_cells() const {
    const std::vector<int>& sel = cur().selection;
    if (sel.size() >= 3) return {sel[0], sel[1], sel[2]};
    if (sel.size() == 2) return {sel[0], sel[1]};
    if (sel.size() == 1 && sel[0] != 0) return {0, sel[0]};
    return {};
}

std::string Session::check_slider_cells(std::span<const int> cells) const {
    for (int s : cells)
        if (s < 0 || s >= kCandidates) return "no candidate " + std::to_string(s + 1) + " (the nine are 1..9)";
    for (size_t i = 0; i < cells.size(); ++i)
        for (size_t j = i + 1; j < cells.size(); ++j)
            if (cells[i] == cells[j])
                return cells.size() == 2 ? "a slider needs two different candidates" : "a plane needs three different candidates";
    for (int s : cells)
        if (is_rejected(s)) return "candidate " + std::to_string(s + 1) + " is rejected: take it back first";
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    return "";
}

std::string Session::enter_slider(std::vector<int> from, std::string source,
                                  const std::function<std::array<evo::EffectAsset, kCandidates>(uint64_t)>& make) {
    Generation g;
    g.parent = state_.current;
    g.origin = Origin::Offspring;
    g.bred_from = std::move(from);
    g.source = std::move(source);
    g.pins = cur().pins;
    Rng rng = state_.rng;  // taken only if the gallery is made
    const uint64_t seed = rng.next();
    if (std::string err = caught([&] { g.candidates = make(seed); }); !err.empty()) return err;
    state_.rng = rng;
    push_generation(std::move(g));
    return "";
}

std::string Session::slider(int from, int to) {
    const int cells[] = {from, to};
    if (std::string err = check_slider_cells(cells); !err.empty()) return err;
    const evo::EffectAsset a = cur().candidates[static_cast<size_t>(from)];
    const evo::EffectAsset b = cur().candidates[static_cast<size_t>(to)];
    return enter_slider({from, to}, "slider from " + std::to_string(from + 1) + " to " + std::to_string(to + 1),
                        [&](uint64_t seed) { return line(a, b, seed); });
}

std::string Session::plane(int a, int b, int c) {
    const int cells[] = {a, b, c};
    if (std::string err = check_slider_cells(cells); !err.empty()) return err;
    const std::array<evo::EffectAsset, 3> corner = {cur().candidates[static_cast<size_t>(a)], cur().candidates[static_cast<size_t>(b)],
                                                    cur().candidates[static_cast<size_t>(c)]};
    const evo::EffectAsset* own[] = {&corner[0], &corner[1], &corner[2]};
    return enter_slider({a, b, c},
                        "plane of " + std::to_string(a + 1) + ", " + std::to_string(b + 1) + " and " + std::to_string(c + 1),
                        [&](uint64_t seed) {
                            std::array<evo::EffectAsset, kCandidates> nine;
                            for (int k = 0; k < kCandidates; ++k) {
                                const std::array<double, 3> w = plane_weights(k);
                                const auto corner_at = std::find(w.begin(), w.end(), 1.0);
                                nine[static_cast<size_t>(k)] =
                                    corner_at != w.end() ? corner[static_cast<size_t>(corner_at - w.begin())]
                                                         : evo::blend(own, w, seed + static_cast<uint64_t>(k));
                            }
                            return nine;
                        });
}

std::string Session::aimed_slider() {
    const int cells[] = {0};
    if (std::string err = check_slider_cells(cells); !err.empty()) return err;
    const evo::Listening listening = evo::listen_to(galleries());
    if (!listening.model.trusted())
        return "the slider cannot aim yet: it learns where you are heading from your picks (a few generations "
               "of them); or select the candidate to slide toward";
    const evo::EffectAsset from = cur().candidates[0];
    evo::BreedSettings b = state_.evolution;
    b.pins = cur().pins;
    return enter_slider({0}, "slider from 1 toward your aim", [&](uint64_t seed) {
        const std::optional<evo::EffectAsset> to = evo::aimed_mutant(from, b, listening, seed, pool_);
        if (!to) throw evo::BreedError("no step toward your aim differs enough from candidate 1; select a candidate to slide toward");
        return line(from, *to, seed);
    });
}

std::array<evo::EffectAsset, kCandidates> Session::line(const evo::EffectAsset& a, const evo::EffectAsset& b, uint64_t seed) {
    std::array<evo::EffectAsset, kCandidates> nine;
    nine.front() = a;
    nine.back() = b;
    for (size_t k = 1; k + 1 < nine.size(); ++k) nine[k] = evo::blend(a, b, static_cast<double>(k) / (kCandidates - 1), seed + k);
    return nine;
}

}  // namespace neatfx::iec
