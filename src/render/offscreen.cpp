#include "render/offscreen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace neatfx::render {

uint64_t steps_for_time(double seconds) {
    if (!(seconds > 0.0)) return 0;
    return static_cast<uint64_t>(std::llround(std::min(seconds, 1e7) / fx::kFixedStep));
}

OrbitCamera auto_frame(const fx::CheckedEffect& effect, uint64_t seed, float fov_deg, float aspect) {
    OrbitCamera cam;
    cam.fov_deg = fov_deg;
    fx::System probe(effect, seed);
    const uint64_t steps = steps_for_time(kFramingTime);
    while (probe.steps() < steps) probe.step_fixed();
    // The box between the 2nd and 98th percentile of the elements on each axis (beam: of the
    // control points, whose hull holds the curves), so a few strays do not shrink the view.
    std::vector<float> axis[3];
    const fx::ElementView e = probe.elements();
    for (size_t i = 0; i < e.px.size(); ++i) {
        if (!std::isfinite(e.px[i]) || !std::isfinite(e.py[i]) || !std::isfinite(e.pz[i])) continue;
        axis[0].push_back(e.px[i]);
        axis[1].push_back(e.py[i]);
        axis[2].push_back(e.pz[i]);
    }
    glm::vec3 lo(0.0f), hi(0.0f);
    for (int a = 0; a < 3 && !axis[0].empty(); ++a) {
        std::vector<float>& v = axis[a];
        std::sort(v.begin(), v.end());
        lo[a] = v[v.size() * 2 / 100];
        hi[a] = v[std::min(v.size() - 1, v.size() * 98 / 100)];
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float pad = effect->settings.particle_size;
    lo -= glm::vec3(pad);
    hi += glm::vec3(pad);
    // The nearest distance at which all eight corners of the box project inside 90% of the
    // view (perspective included), by bisection between "too close" and "surely far enough".
    cam.target = centre;
    auto fits = [&](float d) {
        cam.distance = d;
        const glm::mat4 m = cam.projection(aspect) * cam.view();
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
            const glm::vec4 clip = m * glm::vec4(corner, 1.0f);
            if (clip.w <= cam.near_plane) return false;
            if (std::abs(clip.x / clip.w) > 0.9f || std::abs(clip.y / clip.w) > 0.9f) return false;
        }
        return true;
    };
    const float radius = std::clamp(0.5f * glm::length(hi - lo), 0.5f, 200.0f);
    float near_d = 0.0f, far_d = radius * 40.0f;
    for (int i = 0; i < 40; ++i) {
        const float mid = 0.5f * (near_d + far_d);
        (fits(mid) ? far_d : near_d) = mid;
    }
    cam.distance = std::max(far_d, 1.0f);
    const fx::Vec3 p = probe.position();
    cam.target += glm::vec3(p.x, p.y, p.z);
    return cam;
}

std::optional<OffscreenEffect> OffscreenEffect::create(const fx::CheckedEffect& effect,
                                                       const FrameOptions& options,
                                                       Renderer& renderer, std::string* error) {
    auto target = RenderTarget::create(options.width, options.height, options.samples, error);
    if (!target) return std::nullopt;
    return OffscreenEffect(effect, options, renderer, std::move(*target));
}

OffscreenEffect::OffscreenEffect(const fx::CheckedEffect& effect, const FrameOptions& options,
                                 Renderer& renderer, RenderTarget target)
    : effect_(effect), options_(options), renderer_(&renderer), target_(std::move(target)) {
    system_.emplace(effect_, options_.seed);
    if (options_.camera) {
        camera_.yaw_deg = options_.camera->yaw_deg;
        camera_.pitch_deg = options_.camera->pitch_deg;
        camera_.distance = options_.camera->distance;
        camera_.fov_deg = options_.fov_deg;
        if (effect_->cls == fx::EffectClass::Beam) {
            const fx::Vec3 t = effect_->settings.beam_target;
            camera_.target = 0.5f * glm::vec3(t.x, t.y, t.z);
        }
    } else {
        camera_ = auto_frame(effect_, options_.seed, options_.fov_deg,
                             float(options_.width) / float(std::max(options_.height, 1)));
    }
    camera_.far_plane = std::max(1000.0f, camera_.distance * 4.0f);
}

void OffscreenEffect::advance_to(double seconds) {
    const uint64_t steps = steps_for_time(seconds);
    if (system_->steps() > steps) system_.emplace(effect_, options_.seed);
    while (system_->steps() < steps) system_->step_fixed();
}

Image OffscreenEffect::frame_at(double seconds) {
    advance_to(seconds);
    target_.bind();
    renderer_->clear(options_.background);
    renderer_->draw(*system_, camera_, options_.style, target_.width(), target_.height());
    return target_.read();
}

}  // namespace neatfx::render
