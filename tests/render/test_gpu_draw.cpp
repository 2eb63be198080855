// The GPU path drawn (render/gpu_system.h, Renderer::draw of a GpuSystem): an effect simulated on
// the GPU and drawn straight from its buffer gives the CPU render's picture, within a mean absolute
// difference of 8/255 per colour channel at 256x256, while another effect's picture is farther than
// that; classes the GPU path cannot express are refused by name.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/effect_file.h"
#include "render/offscreen.h"
#include "render_test_util.h"

namespace neatfx::render::test {
namespace {

constexpr double kLimit = 8.0;  ///< the issue's bound, 0..255

/// The frame at `seconds` of `effect` at 256x256, auto-framed, on the CPU or the GPU.
Image frame(const fx::CheckedEffect& effect, bool gpu, double seconds, const fx::CheckedEffect* framing = nullptr) {
    FrameOptions fo;
    fo.width = fo.height = 256;
    fo.gpu = gpu;
    std::string error;
    auto view = OffscreenEffect::create(effect, fo, *gl().renderer, &error);
    EXPECT_TRUE(view.has_value()) << error;
    if (!view) return {};
    if (framing != nullptr) {  // the other effect's camera, so only the effect differs
        auto other = OffscreenEffect::create(*framing, fo, *gl().renderer, &error);
        if (other) view->set_camera(other->camera());
    }
    return view->frame_at(seconds);
}

/// Mean absolute difference of the r, g and b channels over every pixel, 0..255.
double rgb_difference(const Image& a, const Image& b) {
    if (a.rgba.size() != b.rgba.size() || a.empty()) return 255.0;
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) sum += std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
    return sum / double(a.rgba.size() / 4 * 3);
}

/// Pixels brighter than the frame at time 0 (the background) by more than 16 in some channel.
size_t lit_pixels(const Image& image, const Image& background) {
    size_t n = 0;
    for (size_t i = 0; i + 3 < image.rgba.size() && i + 3 < background.rgba.size(); i += 4) {
        bool lit = false;
        for (size_t c = 0; c < 3; ++c) lit = lit || int(image.rgba[i + c]) > int(background.rgba[i + c]) + 16;
        n += lit ? 1 : 0;
    }
    return n;
}

fx::CheckedEffect load(const std::string& name) { return io::load_effect(std::string(NEATFX_SOURCE_DIR) + "/" + name).effect; }

TEST(GpuDraw, TheGpuRenderIsTheCpuRender) {
    NEATFX_REQUIRE_GL();
    const std::vector<std::string> names = {"bench/targets/vortex.neatfx", "bench/targets/fountain.neatfx",
                                            "bench/targets/rain.neatfx", "presets/fire.neatfx", "presets/smoke.neatfx",
                                            "presets/sparks.neatfx"};
    for (const std::string& name : names) {
        const fx::CheckedEffect e = load(name);
        const Image background = frame(e, true, 0.0);
        for (const double t : {1.0, 3.0}) {
            const Image cpu = frame(e, false, t), gpu = frame(e, true, t);
            const double d = rgb_difference(cpu, gpu);
            const size_t lit_gpu = lit_pixels(gpu, background), lit_cpu = lit_pixels(cpu, background);
            std::printf("%-30s t = %.0f s: GPU to CPU %.2f / 255; lit pixels %zu vs %zu\n", name.c_str(), t, d,
                        lit_gpu, lit_cpu);
            EXPECT_LE(d, kLimit) << name << " at " << t << " s";
            // As much of the picture is lit: the effect is there, not a blank frame near the background.
            EXPECT_GT(lit_cpu, 200u) << name;
            EXPECT_GT(double(lit_gpu), 0.7 * double(lit_cpu)) << name << " at " << t << " s";
            EXPECT_LT(double(lit_gpu), 1.3 * double(lit_cpu)) << name << " at " << t << " s";
        }
    }
}

TEST(GpuDraw, AnotherEffectIsFartherThanTheLimit) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect vortex = load("bench/targets/vortex.neatfx"), fire = load("presets/fire.neatfx");
    const double d = rgb_difference(frame(vortex, false, 3.0), frame(fire, true, 3.0, &vortex));
    std::printf("fire on the GPU to the vortex on the CPU, the vortex's camera: %.2f / 255\n", d);
    EXPECT_GT(d, kLimit);
}

TEST(GpuDraw, RewindingRestartsTheSimulation) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect e = load("bench/targets/fountain.neatfx");
    FrameOptions fo;
    fo.width = fo.height = 128;
    fo.gpu = true;
    auto view = OffscreenEffect::create(e, fo, *gl().renderer);
    ASSERT_TRUE(view.has_value());
    const Image first = view->frame_at(1.0);
    (void)view->frame_at(2.5);
    const Image again = view->frame_at(1.0);  // back in time: a new simulation, the same seed
    EXPECT_EQ(first.rgba, again.rgba);
}

TEST(GpuDraw, ClassesTheGpuCannotExpressAreRefusedByName) {
    NEATFX_REQUIRE_GL();
    FrameOptions fo;
    fo.gpu = true;
    for (const fx::EffectClass cls : {fx::EffectClass::Beam, fx::EffectClass::Plane, fx::EffectClass::Trail}) {
        std::string error;
        EXPECT_FALSE(OffscreenEffect::create(test_effect(cls, 3), fo, *gl().renderer, &error).has_value());
        EXPECT_NE(error.find(fx::class_name(cls)), std::string::npos) << error;
    }
}

}  // namespace
}  // namespace neatfx::render::test
