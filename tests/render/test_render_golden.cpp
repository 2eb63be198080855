// Golden-image and look tests: every class renders headless to the image it rendered when the
// golden was made (within a tolerance), and the look responds to what it should.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "io/effect_file.h"
#include "render/image.h"
#include "render/render_target.h"
#include "render_test_util.h"

namespace neatfx::render::test {
namespace {

constexpr double kT = 2.0;  // frame time of the goldens, seconds
constexpr uint64_t kSeed = 11;

class RenderGolden : public ::testing::TestWithParam<fx::EffectClass> {};

TEST_P(RenderGolden, ClassRendersLikeItsGolden) {
    NEATFX_REQUIRE_GL();
    const fx::EffectClass cls = GetParam();
    const Image image = render_at(test_effect(cls, kSeed), small_frame(), kT);
    ASSERT_EQ(image.width, 128);
    // Not trivial: a fair part of the picture is lit.
    EXPECT_GT(mean_brightness(image), 1.0) << fx::class_name(cls);
    expect_matches_golden(image, std::string(fx::class_name(cls)));
}

INSTANTIATE_TEST_SUITE_P(AllClasses, RenderGolden,
                         ::testing::Values(fx::EffectClass::Generic, fx::EffectClass::Beam,
                                           fx::EffectClass::Plane, fx::EffectClass::Trail),
                         [](const auto& info) { return std::string(fx::class_name(info.param)); });

TEST(RenderLook, FourClassesOfOneSeedGiveVisiblyDifferentImages) {
    NEATFX_REQUIRE_GL();
    std::array<Image, 4> images;
    for (int c = 0; c < 4; ++c) {
        images[size_t(c)] = render_at(test_effect(fx::EffectClass(c), kSeed), small_frame(), kT);
    }
    for (int a = 0; a < 4; ++a) {
        for (int b = a + 1; b < 4; ++b) {
            const ImageDiff d = compare_images(images[size_t(a)], images[size_t(b)]);
            EXPECT_GT(d.differing, 0.02) << fx::class_name(fx::EffectClass(a)) << " vs "
                                         << fx::class_name(fx::EffectClass(b));
        }
    }
}

TEST(RenderLook, AdditiveAndAlphaBlendingDiffer) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect e = test_effect(fx::EffectClass::Generic, kSeed);
    FrameOptions additive = small_frame(), alpha = small_frame();
    additive.style.blend = fx::BlendMode::Additive;
    alpha.style.blend = fx::BlendMode::Alpha;
    const Image a = render_at(e, additive, kT), b = render_at(e, alpha, kT);
    const ImageDiff d = compare_images(a, b);
    EXPECT_GT(d.mean, 0.5);
    // Additive glow only adds light: where particles overlap it is at least as bright.
    EXPECT_GT(mean_brightness(a), mean_brightness(b));
}

TEST(RenderLook, TheEffectsBlendSettingIsUsedWhenTheStyleDoesNotOverride) {
    NEATFX_REQUIRE_GL();
    fx::CheckedEffect e = test_effect(fx::EffectClass::Plane, kSeed);
    FrameOptions forced = small_frame();
    forced.style.blend = fx::BlendMode::Alpha;
    e = edited(e, [](fx::Effect& x) { x.settings.blend = fx::BlendMode::Alpha; });
    const ImageDiff d = compare_images(render_at(e, small_frame(), kT), render_at(e, forced, kT));
    EXPECT_EQ(d.max, 0);
}

TEST(RenderLook, SameEffectAndSeedGiveIdenticalPixelsTwice) {
    NEATFX_REQUIRE_GL();
    for (int c = 0; c < 4; ++c) {
        const fx::CheckedEffect e = test_effect(fx::EffectClass(c), kSeed);
        const Image a = render_at(e, small_frame(), kT), b = render_at(e, small_frame(), kT);
        EXPECT_EQ(a.rgba, b.rgba) << fx::class_name(fx::EffectClass(c));
    }
}

TEST(RenderLook, AnotherSeedGivesAnotherPicture) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect e = test_effect(fx::EffectClass::Generic, kSeed);
    FrameOptions other = small_frame();
    other.seed = 2;
    EXPECT_GT(compare_images(render_at(e, small_frame(), kT), render_at(e, other, kT)).differing, 0.001);
}

TEST(RenderLook, ARewoundFrameEqualsTheFrameRenderedFresh) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect e = test_effect(fx::EffectClass::Trail, kSeed);
    std::string error;
    auto view = OffscreenEffect::create(e, small_frame(), *gl().renderer, &error);
    ASSERT_TRUE(view) << error;
    const Image late = view->frame_at(3.0);
    const Image early = view->frame_at(1.0);  // earlier: rebuilt from the seed
    EXPECT_EQ(early.rgba, render_at(e, small_frame(), 1.0).rgba);
    EXPECT_NE(early.rgba, late.rgba);
}

TEST(RenderLook, BillboardsAreOneDrawCallPerSystem) {
    NEATFX_REQUIRE_GL();
    for (fx::EffectClass cls : {fx::EffectClass::Generic, fx::EffectClass::Trail}) {
        (void)render_at(test_effect(cls, kSeed), small_frame(), kT);
        EXPECT_EQ(gl().renderer->last_draw_calls(), 1) << fx::class_name(cls);
    }
}

TEST(RenderLook, GroundGridAndBackgroundShowWithoutParticles) {
    NEATFX_REQUIRE_GL();
    fx::CheckedEffect e = test_effect(fx::EffectClass::Generic, kSeed);
    FrameOptions o = small_frame();
    o.background = {0.2f, 0.4f, 0.6f, 1.0f};
    const Image empty = render_at(e, o, 0.0);  // no particles at time 0
    const uint8_t* p = empty.pixel(3, 3);
    EXPECT_NEAR(p[0], 51, 1);
    EXPECT_NEAR(p[1], 102, 1);
    EXPECT_NEAR(p[2], 153, 1);
    o.style.ground_grid = true;
    EXPECT_GT(compare_images(empty, render_at(e, o, 0.0)).differing, 0.005);
}

TEST(RenderLook, MissingTextureFallsBackToTheGlowWithAWarning) {
    NEATFX_REQUIRE_GL();
    fx::CheckedEffect e = test_effect(fx::EffectClass::Generic, kSeed);
    const Image glow = render_at(e, small_frame(), kT);
    (void)gl().renderer->take_warnings();
    e = edited(e, [](fx::Effect& x) { x.settings.texture = "no_such_texture_anywhere.png"; });
    const Image fallback = render_at(e, small_frame(), kT);
    const auto warnings = gl().renderer->take_warnings();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("no_such_texture_anywhere.png"), std::string::npos) << warnings[0];
    EXPECT_EQ(fallback.rgba, glow.rgba);
}

TEST(RenderLook, BrokenTextureFileFallsBackAndAPngTextureIsUsed) {
    NEATFX_REQUIRE_GL();
    const auto dir = std::filesystem::temp_directory_path() / "neatfx_render_tex";
    std::filesystem::create_directories(dir);
    { std::FILE* f = std::fopen((dir / "broken.png").c_str(), "wb"); std::fputs("not a png", f); std::fclose(f); }
    ASSERT_EQ(write_png(dir / "square.png", Image(16, 16, 255, 255, 255, 255)), "");
    fx::CheckedEffect e = test_effect(fx::EffectClass::Generic, kSeed);
    const Image glow = render_at(e, small_frame(), kT);
    FrameOptions o = small_frame();
    o.style.texture_dir = dir;  // textures are relative to the effect file's folder
    (void)gl().renderer->take_warnings();
    e = edited(e, [](fx::Effect& x) { x.settings.texture = "broken.png"; });
    EXPECT_EQ(render_at(e, o, kT).rgba, glow.rgba);
    EXPECT_EQ(gl().renderer->take_warnings().size(), 1u);
    e = edited(e, [](fx::Effect& x) { x.settings.texture = "square.png"; });
    const Image square = render_at(e, o, kT);
    EXPECT_TRUE(gl().renderer->take_warnings().empty());
    EXPECT_GT(mean_brightness(square), mean_brightness(glow));  // solid quads hold more light
}

TEST(RenderTarget, RefusesBadSizesWithAMessage) {
    NEATFX_REQUIRE_GL();
    std::string error;
    EXPECT_FALSE(RenderTarget::create(0, 64, 0, &error));
    EXPECT_NE(error.find("0x64"), std::string::npos) << error;
    EXPECT_FALSE(RenderTarget::create(64, kMaxTargetSide + 1, 0, &error));
    auto ok = RenderTarget::create(33, 17, 4, &error);
    ASSERT_TRUE(ok) << error;
    EXPECT_EQ(ok->read().rgba.size(), size_t(33) * 17 * 4);
}

TEST(RenderTarget, ReadsBackTopRowFirst) {
    NEATFX_REQUIRE_GL();
    auto target = RenderTarget::create(8, 6, 4);
    ASSERT_TRUE(target);
    target->bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 3, 8, 3);  // GL counts rows from the bottom: this is the top half
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    const Image img = target->read();
    EXPECT_EQ(img.pixel(0, 0)[0], 255);
    EXPECT_EQ(img.pixel(7, 2)[0], 255);
    EXPECT_EQ(img.pixel(0, 3)[0], 0);
    EXPECT_EQ(img.pixel(7, 5)[0], 0);
}

// The editor's use: an empty target resized to its panel, its picture shown as a texture (the
// resolved copy when multisampled), a size it cannot take refused with a message.
TEST(RenderTarget, ResizesAndHoldsItsPictureInATexture) {
    NEATFX_REQUIRE_GL();
    auto texture_red = [](const RenderTarget& t) {
        std::vector<uint8_t> px(size_t(t.width()) * size_t(t.height()) * 4);
        glBindTexture(GL_TEXTURE_2D, t.texture());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        glBindTexture(GL_TEXTURE_2D, 0);
        return px[0] == 255 && px[1] == 0 && px[px.size() - 4] == 255;
    };
    RenderTarget cell;
    EXPECT_EQ(cell.texture(), 0u);
    EXPECT_EQ(cell.width(), 0);
    ASSERT_TRUE(cell.resize(8, 6));
    ASSERT_TRUE(cell.resize(16, 4));
    EXPECT_EQ(cell.width(), 16);
    EXPECT_EQ(cell.height(), 4);
    ASSERT_NE(cell.texture(), 0u);
    cell.bind();
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    RenderTarget::unbind();
    EXPECT_TRUE(texture_red(cell));
    EXPECT_EQ(cell.read().rgba.size(), size_t(16) * 4 * 4);
    std::string error;
    EXPECT_FALSE(cell.resize(0, 4, &error));
    EXPECT_NE(error.find("0x4"), std::string::npos) << error;
    EXPECT_EQ(cell.texture(), 0u);

    auto msaa = RenderTarget::create(8, 6, 4);
    ASSERT_TRUE(msaa);
    msaa->bind();
    glClear(GL_COLOR_BUFFER_BIT);  // still red
    msaa->resolve();
    EXPECT_TRUE(texture_red(*msaa));
}

// Files of the first format (tests/io/data/v1/) migrate as they load and must still run as they
// did: the goldens v1_*.png were rendered by the build before the migration existed (`neatfx
// render FILE --size 128x128 --warmup 2`), and the settings below are that command's, with the
// renderer's later tone mapping off (it changes how every effect looks, not the effect). The
// cameras are those that build's auto-framing chose (its one 3 s snapshot, recorded before the
// framing came to span the effect's life, issue 19), so the effect is compared, not the framing.
TEST(RenderLook, StoredVersionOneFilesLookAsTheyDidBeforeTheMigration) {
    NEATFX_REQUIRE_GL();
    struct Pinned {
        const char* stem;
        float distance;
        glm::vec3 target;
    };
    constexpr Pinned kCameras[] = {
        {"trail", 8.97304344f, {-0.305108488f, -2.01372671f, 0.80630219f}},
        {"evolved_generic", 3.72250557f, {-0.744649768f, 0.567406178f, 0.214756638f}},
        {"handwritten_defaults", 8.24926376f, {0.606183767f, -1.75350738f, -0.382205188f}},
        {"plane", 9.70388603f, {-0.886173964f, 0.548334181f, 0.0978000164f}},
        {"beam", 5.74537945f, {1.46508515f, -2.09326863f, 0.724816859f}},
        {"generic", 8.93340588f, {-0.207840115f, -2.05324173f, 0.641289294f}},
    };
    const std::filesystem::path data = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/io/data/v1";
    int files = 0;
    for (const Pinned& p : kCameras) {
        ++files;
        const evo::EffectAsset asset = io::load_effect(data / (std::string(p.stem) + ".neatfx"));
        FrameOptions o;
        o.width = o.height = 128;
        o.background = glm::vec4(5.0f / 255.0f, 5.0f / 255.0f, 10.0f / 255.0f, 1.0f);
        o.style.texture_dir = data;
        o.style.tone_map = false;
        std::string error;
        auto view = OffscreenEffect::create(asset.effect, o, *gl().renderer, &error);
        ASSERT_TRUE(view.has_value()) << error;
        OrbitCamera cam;  // yaw 30, pitch 20, kDefaultFovDeg, as the auto-framing posed it
        cam.distance = p.distance;
        cam.target = p.target;
        view->set_camera(cam);
        expect_matches_golden(view->frame_at(2.0), std::string("v1_") + p.stem, 8, 0.05);
    }
    size_t stored = 0;
    for (const auto& entry : std::filesystem::directory_iterator(data)) stored += entry.path().extension() == ".neatfx";
    EXPECT_EQ(static_cast<size_t>(files), stored) << "a stored v1 file without a pinned camera";
}

// A file of format 2 whose network reads T (tests/io/data/v2/generic_time.neatfx) loads with the
// time "since start" (tests/io checks the mode) and runs as it did: the goldens v2_generic_time_*.png were rendered by the
// build before time looped (issue 19), at a fixed camera so the framing is not compared, at 2 s
// and at 20 s, where the seconds since the start have moved its colour.
TEST(RenderLook, AStoredVersionTwoFileThatReadsTimeRunsAsItDidBeforeTimeLooped) {
    NEATFX_REQUIRE_GL();
    const std::filesystem::path file = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/io/data/v2/generic_time.neatfx";
    const evo::EffectAsset asset = io::load_effect(file);
    FrameOptions o = small_frame();
    o.camera = CameraPose{30.0f, 20.0f, 6.0f};
    for (const double t : {2.0, 20.0})
        expect_matches_golden(render_at(asset.effect, o, t), "v2_generic_time_" + std::to_string(int(t)), 8, 0.05);
}

}  // namespace
}  // namespace neatfx::render::test
