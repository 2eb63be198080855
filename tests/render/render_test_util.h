// Shared by the render tests: one headless context and renderer per test process (each test
// runs in its own process under ctest), the test effects, and golden-image comparison.
//
// Goldens live in tests/render/golden/*.png (128x128). To refresh them on purpose after a
// deliberate change of the look, run the tests with NEATFX_UPDATE_GOLDENS=1, e.g.
//   NEATFX_UPDATE_GOLDENS=1 ctest --test-dir build -R RenderGolden
// then look at the new PNGs before committing them.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "fx/effect.h"
#include "neat/random.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::render::test {

/// The process's context and renderer, made on first use; the test fails (not crashes) with
/// EGL's reason when there is none.
struct Gl {
    std::optional<HeadlessContext> context;
    std::optional<Renderer> renderer;
    std::string error;
};

inline Gl& gl() {
    static Gl* g = [] {
        auto* s = new Gl;  // lives until exit: the context must outlive every GL object
        s->context = create_headless_context(&s->error);
        if (s->context) s->renderer = Renderer::create(&s->error);
        return s;
    }();
    return *g;
}

#define NEATFX_REQUIRE_GL()                                                          \
    do {                                                                             \
        ASSERT_TRUE(::neatfx::render::test::gl().renderer.has_value())               \
            << "no headless OpenGL: " << ::neatfx::render::test::gl().error;         \
    } while (0)

/// A random effect of class `cls` from `seed`, with a look tuned so the pictures are not
/// trivial at 128x128: bigger particles, a beam ribbon and planes that read at that size.
inline fx::CheckedEffect test_effect(fx::EffectClass cls, uint64_t seed) {
    Rng rng(seed);
    fx::Effect e = neatfx::fixtures::minimal_effect(cls, rng).edit();
    e.settings.particle_size = 0.4f;
    e.settings.quad_size = 0.6f;
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

/// `effect` changed by `change(fx::Effect&)` and checked again.
template <class Change>
fx::CheckedEffect edited(const fx::CheckedEffect& effect, Change change) {
    fx::Effect e = effect.edit();
    change(e);
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

/// 128x128 options, no MSAA (cheaper, and the same on every llvmpipe), seed 1.
inline FrameOptions small_frame(int size = 128) {
    FrameOptions o;
    o.width = o.height = size;
    o.samples = 0;
    o.seed = 1;
    return o;
}

/// Renders `effect` at frame time `t` with `options`.
inline Image render_at(const fx::CheckedEffect& effect, const FrameOptions& options, double t) {
    std::string error;
    auto view = OffscreenEffect::create(effect, options, *gl().renderer, &error);
    EXPECT_TRUE(view.has_value()) << error;
    if (!view) return {};
    return view->frame_at(t);
}

inline std::filesystem::path golden_dir() { return NEATFX_GOLDEN_DIR; }

/// Compares `image` with golden/<name>.png: per-channel max difference <= max_diff and mean
/// absolute difference <= max_mean (0..255). With NEATFX_UPDATE_GOLDENS=1 writes the golden.
inline void expect_matches_golden(const Image& image, const std::string& name, int max_diff = 64,
                                  double max_mean = 1.0) {
    const std::filesystem::path path = golden_dir() / (name + ".png");
    const char* update = std::getenv("NEATFX_UPDATE_GOLDENS");
    if (update != nullptr && std::string(update) == "1") {
        ASSERT_EQ(write_png(path, image), "");
        std::printf("updated golden %s\n", path.string().c_str());
        return;
    }
    std::string error;
    auto golden = read_image(path, &error);
    ASSERT_TRUE(golden.has_value()) << error << " (run with NEATFX_UPDATE_GOLDENS=1 to create it)";
    const ImageDiff d = compare_images(image, *golden);
    if (d.max > max_diff || d.mean > max_mean) {
        const std::filesystem::path actual =
            std::filesystem::temp_directory_path() / ("neatfx_actual_" + name + ".png");
        (void)write_png(actual, image);
        ADD_FAILURE() << name << ": max difference " << d.max << " (limit " << max_diff
                      << "), mean " << d.mean << " (limit " << max_mean << "); the render is in "
                      << actual.string();
    }
}

}  // namespace neatfx::render::test
