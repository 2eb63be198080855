#include "clip/target.h"

#include <algorithm>

namespace neatfx::clip {

ClipTarget clip_target(const Clip& clip) {
    Clip head;
    head.fps = clip.fps;
    const size_t n = std::min(clip.frames.size(), size_t(kTargetFrames));
    head.frames.assign(clip.frames.begin(), clip.frames.begin() + static_cast<std::ptrdiff_t>(n));
    const Frames frames = downsample(head);
    ClipTarget t;
    t.want = describe(frames);
    t.splat.frames = frames.count;
    t.splat.fps = frames.fps;
    t.splat.aspect = clip.height() > 0 ? float(clip.width()) / float(clip.height()) : 1.0f;
    return t;
}

double clip_distance(const ClipTarget& target, const fx::CheckedEffect& effect) {
    return descriptor_distance(target.want, describe(splat(effect, target.splat)));
}

std::optional<render::CameraPose> target_camera(const std::filesystem::path& path, const std::string& text,
                                                std::string_view field, std::string* error) {
    error->clear();
    if (text.empty()) return std::nullopt;
    if (!is_clip_path(path)) {
        *error = std::string(field) +
                 " is for a clip target (an effect target is compared by what it does, seen from no camera)";
        return std::nullopt;
    }
    std::optional<render::CameraPose> pose = render::parse_camera_pose(text);
    if (!pose) *error = render::camera_pose_error(field, text);
    return pose;
}

}  // namespace neatfx::clip
