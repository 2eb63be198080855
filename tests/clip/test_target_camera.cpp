// The camera typed for a search target, the one rule the CLI (evolve-to --camera, render
// --camera) and the editor's Evolve toward share: the pose text (render/camera.h) read or refused
// with its message, and a camera only with a clip target (clip/target.h). No files are read.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "clip/target.h"
#include "render/camera.h"

namespace neatfx::clip {
namespace {

TEST(CameraPoseText, ReadsYawPitchDistance) {
    const auto pose = render::parse_camera_pose("120,-50.5,30");
    ASSERT_TRUE(pose);
    EXPECT_EQ(pose->yaw_deg, 120.0f);
    EXPECT_EQ(pose->pitch_deg, -50.5f);
    EXPECT_EQ(pose->distance, 30.0f);
}

TEST(CameraPoseText, RefusesWhatIsNoPose) {
    for (const char* bad : {"", "120,50", "120,50,30,4", "120,50,30x", "a,b,c", "1,2,0", "1,2,-3", "nan,2,3",
                            "1,inf,3", "1,2,1e6"}) {
        EXPECT_FALSE(render::parse_camera_pose(bad)) << bad;
    }
    EXPECT_TRUE(render::parse_camera_pose("0,0,100000"));
}

TEST(CameraPoseText, TheMessageNamesTheFieldAndTheText) {
    EXPECT_EQ(render::camera_pose_error("--camera", "120,50"), "--camera \"120,50\": expected yaw,pitch,dist (dist > 0)");
    EXPECT_EQ(render::camera_pose_error("camera", "1,2,-3"), "camera \"1,2,-3\": expected yaw,pitch,dist (dist > 0)");
}

TEST(TargetCamera, NoneTypedIsFramedAutomatically) {
    std::string error = "stale";
    EXPECT_FALSE(target_camera("clip.gif", "", "camera", &error));
    EXPECT_EQ(error, "");
    EXPECT_FALSE(target_camera("fire.neatfx", "", "camera", &error));
    EXPECT_EQ(error, "");
}

TEST(TargetCamera, AClipTakesItsPose) {
    std::string error;
    // A folder counts as one of .png frames (is_clip_path); any folder will do.
    for (const std::string& clip : {std::string("side.gif"), std::string("sheet.png"),
                                   std::filesystem::temp_directory_path().string()}) {
        const auto pose = target_camera(clip, "120,50,30", "camera", &error);
        ASSERT_TRUE(pose) << clip;
        EXPECT_EQ(error, "") << clip;
        EXPECT_EQ(pose->yaw_deg, 120.0f);
        EXPECT_EQ(pose->distance, 30.0f);
    }
}

TEST(TargetCamera, AMalformedPoseIsRefusedWithItsMessage) {
    std::string error;
    EXPECT_FALSE(target_camera("side.gif", "120,50", "camera", &error));
    EXPECT_EQ(error, render::camera_pose_error("camera", "120,50"));
}

TEST(TargetCamera, AnEffectTargetRefusesACameraByName) {
    std::string error;
    EXPECT_FALSE(target_camera("fire.neatfx", "120,50,30", "--camera", &error));
    EXPECT_EQ(error.rfind("--camera is for a clip target", 0), 0u) << error;
}

}  // namespace
}  // namespace neatfx::clip
