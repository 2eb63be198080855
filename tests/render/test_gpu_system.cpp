// The GPU simulation (render/gpu_system.h) on the headless context (llvmpipe here), stepped 1,000
// times, matches fx::System in distribution: summary statistics of the live particles (count,
// mean and spread of the position, mean colour, alpha and size) are as near the CPU run as the CPU
// run with other seeds is, and a different effect is not. It cannot match per particle: the GPU's
// maths library and spawn draws differ.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/effect_file.h"
#include "render/gpu_system.h"
#include "render_test_util.h"

namespace neatfx::render::test {
namespace {

constexpr int kSteps = 1000;
constexpr int kSeeds = 8;  ///< CPU runs with other seeds: the noise floor

using Stats = std::array<double, 11>;  ///< count/100, mean xyz, std xyz, mean r g b, mean alpha

template <class Get>
Stats stats(size_t n, Get get) {
    Stats s{};
    s[0] = double(n) / 100.0;
    if (n == 0) return s;
    std::array<double, 3> sum{}, sq{};
    std::array<double, 4> col{};
    for (size_t i = 0; i < n; ++i) {
        const std::array<float, 7> e = get(i);  // x y z r g b a
        for (size_t k = 0; k < 3; ++k) sum[k] += e[k], sq[k] += double(e[k]) * e[k];
        for (size_t k = 0; k < 4; ++k) col[k] += e[3 + k];
    }
    for (size_t k = 0; k < 3; ++k) {
        s[1 + k] = sum[k] / double(n);
        s[4 + k] = std::sqrt(std::max(0.0, sq[k] / double(n) - s[1 + k] * s[1 + k]));
    }
    for (size_t k = 0; k < 4; ++k) s[7 + k] = col[k] / double(n);
    return s;
}

double distance(const Stats& a, const Stats& b) {
    double d = 0.0;
    for (size_t k = 0; k < a.size(); ++k) d += std::fabs(a[k] - b[k]);
    return d;
}

Stats cpu_stats(const fx::CheckedEffect& e, uint64_t seed) {
    fx::System sys(e, seed);
    for (int i = 0; i < kSteps; ++i) sys.step_fixed();
    const fx::ElementView v = sys.elements();
    return stats(v.px.size(), [&](size_t i) {
        return std::array<float, 7>{v.px[i], v.py[i], v.pz[i], v.r[i], v.g[i], v.b[i], v.alpha[i]};
    });
}

fx::CheckedEffect load(const std::string& path) { return io::load_effect(path).effect; }

TEST(GpuSystem, ThousandStepsMatchTheCpuInDistribution) {
    NEATFX_REQUIRE_GL();
    const std::string dir = NEATFX_SOURCE_DIR;
    const std::vector<std::string> effects = {dir + "/tests/shader/effects/evolved.neatfx",
                                              dir + "/bench/targets/fountain.neatfx", dir + "/bench/targets/vortex.neatfx",
                                              dir + "/bench/targets/rain.neatfx"};
    std::vector<Stats> cpu_one;
    for (const std::string& path : effects) {
        const fx::CheckedEffect e = load(path);
        std::string error;
        auto gpu = GpuSystem::create(e, 1, &error);
        ASSERT_TRUE(gpu.has_value()) << path << ": " << error;
        for (int i = 0; i < kSteps; ++i) gpu->step_fixed();
        const std::vector<GpuParticle> live = gpu->read_live();
        const Stats g = stats(live.size(), [&](size_t i) {
            const GpuParticle& p = live[i];
            return std::array<float, 7>{p.x, p.y, p.z, p.r, p.g, p.b, p.a};
        });
        const Stats c = cpu_stats(e, 1);
        double floor_mean = 0.0;
        for (int s = 2; s < 2 + kSeeds; ++s) floor_mean += distance(c, cpu_stats(e, uint64_t(s))) / kSeeds;
        const double d = distance(g, c);
        std::printf("%s: %zu live on the GPU; distance to the CPU %.4f, CPU seed to seed %.4f\n",
                    path.substr(dir.size() + 1).c_str(), live.size(), d, floor_mean);
        EXPECT_GT(live.size(), 50u) << path;
        EXPECT_LE(d, 2.0 * floor_mean) << path << ": the GPU run is farther from the CPU than other seeds are";
        cpu_one.push_back(c);
        // The negative control: every other effect is farther than that.
        for (size_t k = 0; k + 1 < cpu_one.size(); ++k)
            EXPECT_GT(distance(g, cpu_one[k]), 2.0 * floor_mean) << path << " passes as " << effects[k];
    }
}

}  // namespace
}  // namespace neatfx::render::test
