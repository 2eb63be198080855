// clip/descriptor.h and clip/target.h against the GL render: each of the eight benchmark targets
// rendered headless (EGL) into a GIF and read back is closer, by clip_distance (the search's), to
// its own effect than to any other target (it prints the distances: the splat's calibration); a
// clip seen from a given camera is closer to its effect when the splat is told that camera; a
// static backdrop drops out with the median.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "clip/descriptor.h"
#include "clip/target.h"
#include "io/effect_file.h"
#include "render/framing.h"
#include "render/gif.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/renderer.h"

namespace neatfx::clip {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 30, kSize = 128;
constexpr double kFps = 15.0, kWarmup = 3.0;

/// The effect's frames as `neatfx render --frames 30 --fps 15 --size 128x128` draws them,
/// through a GIF file and read_clip.
std::optional<Clip> rendered_clip(const fx::CheckedEffect& effect, render::Renderer& renderer, const fs::path& gif,
                                  std::string* error, std::optional<render::CameraPose> camera = std::nullopt) {
    render::FrameOptions fo;
    fo.width = fo.height = kSize;
    fo.camera = camera;
    auto off = render::OffscreenEffect::create(effect, fo, renderer, error);
    if (!off) return std::nullopt;
    std::vector<render::Image> frames;
    for (int k = 0; k < kFrames; ++k) frames.push_back(off->frame_at(kWarmup + k / kFps));
    if (std::string e = render::write_gif(gif, frames, kFps); !e.empty()) {
        *error = e;
        return std::nullopt;
    }
    return read_clip(gif);
}

/// Eight 64x64 frames of a 8x8 orange square moving right, over a uniform backdrop of `grey`.
Clip moving_square(uint8_t grey, int dx = 4) {
    Clip clip;
    clip.fps = 10.0;
    for (int k = 0; k < 8; ++k) {
        render::Image im(64, 64, grey, grey, grey, 255);
        for (int y = 28; y < 36; ++y)
            for (int x = 8 + dx * k; x < 16 + dx * k; ++x) {
                uint8_t* p = im.pixel(x, y);
                p[0] = 255, p[1] = uint8_t(std::min(255, grey + 120)), p[2] = grey;
            }
        clip.frames.push_back(im);
    }
    return clip;
}

TEST(ClipDescriptor, TheMedianRemovesAStaticBackdrop) {
    const auto on_black = describe(downsample(moving_square(0)));
    const auto on_grey = describe(downsample(moving_square(60)));
    const auto still = describe(downsample(moving_square(0, 0)));
    // A backdrop adds nothing but a little hue; a square that stands still has no foreground.
    EXPECT_LT(descriptor_distance(on_black, on_grey), 0.25);
    EXPECT_GT(descriptor_distance(on_black, still), 1.0);
    EXPECT_EQ(descriptor_distance(on_black, on_black), 0.0);
    EXPECT_EQ(describe(downsample(moving_square(0))), on_black);  // deterministic
}

TEST(ClipDescriptor, ARenderedClipIsClosestToItsOwnEffect) {
    std::string error;
    auto context = render::create_headless_context(&error);
    ASSERT_TRUE(context) << "no headless OpenGL: " << error;
    auto renderer = render::Renderer::create(&error);
    ASSERT_TRUE(renderer) << error;
    std::vector<std::string> names;
    std::vector<fx::CheckedEffect> effects;
    for (const auto& entry : fs::directory_iterator(fs::path(NEATFX_SOURCE_DIR) / "bench" / "targets")) names.push_back(entry.path().string());
    std::sort(names.begin(), names.end());
    ASSERT_GE(names.size(), 8u);
    for (const auto& n : names) effects.push_back(io::load_effect(n).effect);
    const fs::path gif = fs::temp_directory_path() / "neatfx_clip_descriptor.gif";
    for (size_t i = 0; i < effects.size(); ++i) {
        auto clip = rendered_clip(effects[i], *renderer, gif, &error);
        ASSERT_TRUE(clip) << error;
        const ClipTarget target = clip_target(*clip);  // the search's distance (clip/target.h)
        EXPECT_EQ(target.splat.frames, kFrames);
        EXPECT_NEAR(target.splat.fps, kFps, 0.01);
        const double own = clip_distance(target, effects[i]);
        double nearest_other = 1e300;
        size_t nearest = i;
        for (size_t j = 0; j < effects.size(); ++j) {
            const double d = clip_distance(target, effects[j]);
            if (j != i && d < nearest_other) nearest_other = d, nearest = j;
        }
        std::printf("%-40s clip to its splat %.3f, to the nearest other (%s) %.3f\n",
                    fs::path(names[i]).filename().c_str(), own, fs::path(names[nearest]).filename().c_str(), nearest_other);
        EXPECT_LT(own, nearest_other) << names[i] << " is closer to " << names[nearest];
    }
    fs::remove(gif);
}

TEST(ClipDescriptor, AClipFromAGivenCameraIsCloserWhenTheSplatHasThatCamera) {
    // Seen from the side and far off (not neatfx render's framing), the clip matches its own
    // effect better when the splat projects from the same camera than when it frames by itself.
    std::string error;
    auto context = render::create_headless_context(&error);
    ASSERT_TRUE(context) << "no headless OpenGL: " << error;
    auto renderer = render::Renderer::create(&error);
    ASSERT_TRUE(renderer) << error;
    const fs::path gif = fs::temp_directory_path() / "neatfx_clip_camera.gif";
    for (const char* name : {"campfire", "vortex", "spiral"}) {
        const fs::path file = fs::path(NEATFX_SOURCE_DIR) / "bench" / "targets" / (std::string(name) + ".neatfx");
        const fx::CheckedEffect effect = io::load_effect(file.string()).effect;
        const render::CameraPose pose{120.0f, 50.0f, 2.5f * render::auto_frame(effect, 1, render::kDefaultFovDeg).distance};
        auto clip = rendered_clip(effect, *renderer, gif, &error, pose);
        ASSERT_TRUE(clip) << error;
        ClipTarget given = clip_target(*clip);
        const ClipTarget framed = given;
        given.splat.camera = pose;
        const double with_camera = clip_distance(given, effect), framed_itself = clip_distance(framed, effect);
        std::printf("%-10s from yaw 120, pitch 50, %.1f units: with the camera %.3f, framed by itself %.3f\n", name,
                    pose.distance, with_camera, framed_itself);
        EXPECT_LT(with_camera, framed_itself) << name;
    }
    fs::remove(gif);
}

}  // namespace
}  // namespace neatfx::clip
