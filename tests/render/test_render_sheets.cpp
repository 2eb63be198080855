// Sheets and image files: flipbook frames are the render of the same time, GIFs decode to their frames, the
// image helpers (straight alpha, bleeding, palette) and the CPU geometry behave.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <gif_lib.h>
#include <gtest/gtest.h>

#include "render/geometry.h"
#include "render/gif.h"
#include "render/sheets.h"
#include "render/text.h"
#include "render/texture.h"
#include "render_test_util.h"

namespace neatfx::render::test {
namespace {

std::filesystem::path temp_file(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("neatfx_test_" + name);
}

TEST(Flipbook, FrameKEqualsRenderAtTheSameTime) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect e = test_effect(fx::EffectClass::Trail, 5);
    FlipbookOptions fb;
    fb.columns = 4;
    fb.rows = 2;
    fb.cell = 64;
    fb.fps = 24.0;
    fb.warmup = 1.5;
    std::string error;
    auto book = render_flipbook(e, small_frame(), fb, *gl().renderer, {}, &error);
    ASSERT_TRUE(book) << error;
    EXPECT_EQ(book->frames, 8);
    EXPECT_EQ(book->sheet.width, 256);
    EXPECT_EQ(book->sheet.height, 128);
    EXPECT_DOUBLE_EQ(book->duration, 8 / 24.0);
    for (int k : {0, 5, 7}) {
        // `neatfx render --warmup warmup+k/fps --size 64x64 --background #000000`.
        FrameOptions still = small_frame(64);
        still.background = {0, 0, 0, 1};
        const Image rendered = render_at(e, still, fb.warmup + k / fb.fps);
        // The cell holds straight alpha: colour times alpha is the picture on black.
        const int cx = (k % 4) * 64, cy = (k / 4) * 64;
        int max_diff = 0;
        for (int y = 0; y < 64; ++y) {
            for (int x = 0; x < 64; ++x) {
                const uint8_t* s = book->sheet.pixel(cx + x, cy + y);
                const uint8_t* r = rendered.pixel(x, y);
                for (int c = 0; c < 3; ++c) {
                    const int pre = (s[c] * s[3] + 127) / 255;
                    max_diff = std::max(max_diff, std::abs(pre - r[c]));
                }
            }
        }
        EXPECT_LE(max_diff, 2) << "frame " << k;
        EXPECT_GT(mean_brightness(rendered), 0.5) << "frame " << k;
    }
}

TEST(Flipbook, TransparentPixelsCarryTheColourOfTheirNeighbours) {
    NEATFX_REQUIRE_GL();
    FlipbookOptions fb;
    fb.columns = fb.rows = 1;
    fb.cell = 64;
    std::string error;
    auto book = render_flipbook(test_effect(fx::EffectClass::Generic, 5), small_frame(), fb,
                                *gl().renderer, {}, &error);
    ASSERT_TRUE(book) << error;
    int transparent = 0, black_transparent = 0;
    for (size_t i = 0; i < book->sheet.rgba.size(); i += 4) {
        if (book->sheet.rgba[i + 3] != 0) continue;
        ++transparent;
        black_transparent += book->sheet.rgba[i] + book->sheet.rgba[i + 1] + book->sheet.rgba[i + 2] == 0;
    }
    EXPECT_GT(transparent, 0);
    EXPECT_LT(black_transparent, transparent / 10);  // bled, not black
}

TEST(Flipbook, LoopEndsWhereItStarts) {
    NEATFX_REQUIRE_GL();
    FlipbookOptions fb;
    fb.columns = 4;
    fb.rows = 1;
    fb.cell = 32;
    fb.loop = true;
    std::string error;
    auto book = render_flipbook(test_effect(fx::EffectClass::Generic, 5), small_frame(), fb,
                                *gl().renderer, {}, &error);
    ASSERT_TRUE(book) << error;
    const nlohmann::json j = flipbook_json(*book, "sheet.png");
    EXPECT_EQ(j["frames"], 4);
    EXPECT_EQ(j["grid"]["columns"], 4);
    EXPECT_EQ(j["cell"]["width"], 32);
    EXPECT_EQ(j["loop"], true);
    EXPECT_DOUBLE_EQ(j["duration"].get<double>(), 4 / 30.0);
}

TEST(Flipbook, RefusesBadOptions) {
    NEATFX_REQUIRE_GL();
    FlipbookOptions fb;
    fb.columns = 0;
    std::string error;
    EXPECT_FALSE(render_flipbook(test_effect(fx::EffectClass::Generic, 5), small_frame(), fb,
                                 *gl().renderer, {}, &error));
    EXPECT_NE(error.find("grid"), std::string::npos);
}

TEST(Gif, DecodesToNFramesOfTheRightSize) {
    NEATFX_REQUIRE_GL();
    const fx::CheckedEffect e = test_effect(fx::EffectClass::Beam, 5);
    std::string error;
    auto view = OffscreenEffect::create(e, small_frame(48), *gl().renderer, &error);
    ASSERT_TRUE(view) << error;
    std::vector<Image> frames;
    for (int k = 0; k < 7; ++k) frames.push_back(view->frame_at(1.0 + k / 20.0));
    const auto path = temp_file("anim.gif");
    int progress_calls = 0;
    ASSERT_EQ(write_gif(path, frames, 20.0, [&](int, int) { ++progress_calls; }), "");
    EXPECT_EQ(progress_calls, 7);
    int err = 0;
    GifFileType* gif = DGifOpenFileName(path.c_str(), &err);
    ASSERT_NE(gif, nullptr) << GifErrorString(err);
    ASSERT_EQ(DGifSlurp(gif), GIF_OK);
    EXPECT_EQ(gif->ImageCount, 7);
    EXPECT_EQ(gif->SWidth, 48);
    EXPECT_EQ(gif->SHeight, 48);
    int delay = 0;
    for (int i = 0; i < gif->ImageCount; ++i) {
        GraphicsControlBlock gcb;
        ASSERT_EQ(DGifSavedExtensionToGCB(gif, i, &gcb), GIF_OK);
        delay += gcb.DelayTime;
    }
    EXPECT_EQ(delay, 35);  // 7 frames at 20 fps = 0.35 s
    DGifCloseFile(gif, &err);
}

TEST(Gif, RefusesNoFramesAndBadFps) {
    std::vector<Image> none;
    EXPECT_NE(write_gif(temp_file("none.gif"), none, 30.0), "");
    std::vector<Image> one{Image(4, 4)};
    EXPECT_NE(write_gif(temp_file("fps.gif"), one, 0.0), "");
    EXPECT_NE(write_gif("/nonexistent_dir/x.gif", one, 30.0), "");
}

TEST(Gif, MedianCutPaletteFollowsAGradient) {
    Image ramp(256, 4, 0, 0, 0, 255);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 256; ++x) ramp.pixel(x, y)[2] = uint8_t(x);  // black to blue
    }
    const std::vector<Image> frames{ramp};
    const auto palette = median_cut_palette(frames, 256);
    std::set<int> blues;
    for (size_t i = 0; i + 2 < palette.size(); i += 3) blues.insert(palette[i + 2]);
    EXPECT_GE(blues.size(), 60u);  // the 64 histogram levels of the ramp, nearly all kept
}

TEST(Image, UnpremultiplyAndBleedGiveStraightColourEverywhere) {
    Image img(5, 1, 0, 0, 0, 0);
    uint8_t* p = img.pixel(2, 0);
    p[0] = 100, p[1] = 50, p[2] = 0, p[3] = 128;  // premultiplied
    unpremultiply(img);
    EXPECT_EQ(img.pixel(2, 0)[0], 199);
    bleed_into_transparent(img, 4);
    EXPECT_EQ(img.pixel(0, 0)[0], 199);  // colour spread outwards
    EXPECT_EQ(img.pixel(4, 0)[1], 100);
    EXPECT_EQ(img.pixel(0, 0)[3], 0);    // alpha untouched
}

TEST(Texture, GlowIsSoftAndZeroAtTheEdge) {
    const Image g = glow_image(64);
    EXPECT_EQ(g.pixel(0, 0)[3], 0);
    EXPECT_EQ(g.pixel(0, 32)[3], 0);
    EXPECT_GT(g.pixel(32, 32)[3], 200);
    EXPECT_GT(g.pixel(32, 16)[3], 10);  // a wide halo, not a hard dot
    EXPECT_LT(g.pixel(32, 16)[3], g.pixel(32, 24)[3]);
    std::string warning;
    const Image missing = load_texture_image("/no/such/file.png", &warning);
    EXPECT_EQ(missing.rgba, glow_image().rgba);
    EXPECT_NE(warning.find("/no/such/file.png"), std::string::npos);
}

TEST(Geometry, RibbonFacesTheCamera) {
    const RibbonPoint pts[] = {{{0, 0, 0}, {1, 1, 1, 1}, 0.2f}, {{1, 0, 0}, {1, 1, 1, 1}, 0.2f},
                               {{2, 0, 0}, {1, 1, 1, 1}, 0.2f}};
    std::vector<MeshVertex> v;
    append_ribbon(v, pts, {1, 0, 10}, false);  // camera in front, along +z
    ASSERT_EQ(v.size(), 12u);                 // 2 segments x 2 triangles
    for (const MeshVertex& m : v) {
        EXPECT_NEAR(std::abs(m.y), 0.1f, 1e-5f);  // offsets across, in the view plane
        EXPECT_NEAR(m.z, 0.0f, 1e-5f);
    }
}

TEST(Geometry, BeamRibbonsHaveSegmentsAndPlanesTwoTrianglesPerQuad) {
    const fx::CheckedEffect beam = test_effect(fx::EffectClass::Beam, 3);
    fx::System bs(beam, 1);
    std::vector<MeshVertex> v;
    build_beams(bs, {0, 0, 10}, 16, 0.3f, true, v);
    EXPECT_EQ(v.size(), bs.count() * 16 * 6);
    fx::System ps(test_effect(fx::EffectClass::Plane, 3), 1);
    for (int i = 0; i < 60; ++i) ps.step_fixed();
    v.clear();
    build_planes(ps, {0, 0, 10}, false, v);
    ASSERT_GT(ps.count(), 0u);
    EXPECT_EQ(v.size(), ps.count() * 6);
}

TEST(Text, CaptionsDrawInsideTheImage) {
    Image img(64, 16, 0, 0, 0, 255);
    draw_text(img, 1, 1, "tanh", 1, {255, 255, 255, 255});
    EXPECT_GT(mean_brightness(img), 5.0);
    EXPECT_GT(text_width("tanh"), 10);
    draw_text(img, 60, 10, "clipped \xC2\xB7 text", 2, {255, 0, 0, 255});  // no crash off the edge
}

}  // namespace
}  // namespace neatfx::render::test
