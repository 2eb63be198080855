// A reference clip as a search target: its image descriptor, the distance of a candidate effect
// to it through the CPU splat of the same frames (clip/descriptor.h), for search::search_toward's
// TargetDistance, and the camera a designer types for it (the CLI's and the editor's rule).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clip/clip.h"
#include "clip/descriptor.h"
#include "fx/effect.h"
#include "render/camera.h"

namespace neatfx::clip {

/// Frames of a clip the target describes: the first ones, at most this many (the splat's cost).
inline constexpr int kTargetFrames = 60;
/// The distance that counts as there: about the median distance between a GL-rendered clip of
/// an effect and that effect's own splat (calibrated on the eight benchmark targets).
inline constexpr double kNoiseFloor = 0.4;

struct ClipTarget {
    std::vector<double> want;  ///< the clip's descriptor
    SplatOptions splat;        ///< how a candidate's frames are made to compare with it
};

/// The target of `clip`'s first kTargetFrames frames at its fps (30 when it gives none), 3 s of
/// warm-up as `neatfx render` has by default, its aspect.
ClipTarget clip_target(const Clip& clip);

/// The descriptor distance from `effect`'s splat to the target.
double clip_distance(const ClipTarget& target, const fx::CheckedEffect& effect);

/// The camera typed for the target `path` names, as `neatfx render --camera` takes it: nullopt
/// for "" (framed automatically), else the pose. A camera with a target that is no clip
/// (is_clip_path: an effect is compared by what it does, seen from no camera) or a malformed
/// pose (render::camera_pose_error) is refused: nullopt, and `*error` says why, `field` naming
/// where it was typed ("--camera", "camera"). `*error` is "" otherwise.
std::optional<render::CameraPose> target_camera(const std::filesystem::path& path, const std::string& text,
                                                std::string_view field, std::string* error);

}  // namespace neatfx::clip
