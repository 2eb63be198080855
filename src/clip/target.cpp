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

}  // namespace neatfx::clip
