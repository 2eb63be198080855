// Framing an effect over its whole life (render/framing.h).
#include "render/framing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "evo/descriptor.h"
#include "fx/system.h"
#include "render/offscreen.h"

namespace neatfx::render {

double framing_seconds(const fx::EffectSettings& s) {
    const double life = s.ttl_max;
    const bool loops = s.input_time && s.time_mode == fx::TimeMode::Loop;
    double cycle = loops ? static_cast<double>(s.loop_period) : life;
    if (s.burst_count > 0 && s.burst_interval > 0.0f) cycle = std::max(cycle, static_cast<double>(s.burst_interval));
    return std::clamp(life + cycle, kMinFramingSeconds, kMaxFramingSeconds);
}

Bounds effect_bounds(const fx::CheckedEffect& effect, uint64_t seed) {
    double scale = 1.0;
    fx::System probe(evo::thinned_effect(effect, kFramingElements, &scale), seed);
    const uint64_t end = steps_for_time(framing_seconds(effect->settings));
    const uint64_t every = std::max<uint64_t>(1, steps_for_time(kFramingInterval));
    bool any = false;
    Bounds box;
    std::vector<float> axis[3];
    while (probe.steps() < end) {
        for (uint64_t k = 0; k < every && probe.steps() < end; ++k) probe.step_fixed();
        const fx::ElementView e = probe.elements();
        for (auto& a : axis) a.clear();
        for (size_t i = 0; i < e.px.size(); ++i) {
            if (!std::isfinite(e.px[i]) || !std::isfinite(e.py[i]) || !std::isfinite(e.pz[i])) continue;
            axis[0].push_back(e.px[i]);
            axis[1].push_back(e.py[i]);
            axis[2].push_back(e.pz[i]);
        }
        if (axis[0].empty()) continue;
        for (int a = 0; a < 3; ++a) {
            std::vector<float>& v = axis[a];
            const auto lo = v.begin() + static_cast<std::ptrdiff_t>(v.size() * 2 / 100);
            const auto hi = v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size() - 1, v.size() * 98 / 100));
            std::nth_element(v.begin(), lo, v.end());
            const float l = *lo;
            std::nth_element(v.begin(), hi, v.end());
            box.lo[a] = any ? std::min(box.lo[a], l) : l;
            box.hi[a] = any ? std::max(box.hi[a], *hi) : *hi;
        }
        any = true;
    }
    // Half the widest a particle gets (its size curve, and the Size output's up to twice).
    const fx::EffectSettings& s = effect->settings;
    const float pad = 0.5f * s.particle_size * std::max({1.0f, s.size_start, s.size_end}) * (s.output_size ? 2.0f : 1.0f);
    box.lo -= glm::vec3(pad);
    box.hi += glm::vec3(pad);
    return box;
}

Bounds bounds_union(std::span<const Bounds> boxes) {
    Bounds out;
    for (size_t i = 0; i < boxes.size(); ++i) {
        out.lo = i == 0 ? boxes[i].lo : glm::min(out.lo, boxes[i].lo);
        out.hi = i == 0 ? boxes[i].hi : glm::max(out.hi, boxes[i].hi);
    }
    return out;
}

OrbitCamera frame_bounds(const Bounds& box, float fov_deg, float aspect) {
    OrbitCamera cam;
    cam.fov_deg = fov_deg;
    cam.target = 0.5f * (box.lo + box.hi);
    // The nearest distance at which all eight corners project inside 90% of the view, by
    // bisection between "too close" and "surely far enough".
    auto fits = [&](float d) {
        cam.distance = d;
        const glm::mat4 m = cam.projection(aspect) * cam.view();
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                                   (c & 4) ? box.hi.z : box.lo.z);
            const glm::vec4 clip = m * glm::vec4(corner, 1.0f);
            if (clip.w <= cam.near_plane) return false;
            if (std::abs(clip.x / clip.w) > 0.9f || std::abs(clip.y / clip.w) > 0.9f) return false;
        }
        return true;
    };
    const float radius = std::clamp(0.5f * glm::length(box.hi - box.lo), 0.5f, 200.0f);
    float near_d = 0.0f, far_d = radius * 40.0f;
    for (int i = 0; i < 40; ++i) {
        const float mid = 0.5f * (near_d + far_d);
        (fits(mid) ? far_d : near_d) = mid;
    }
    cam.distance = std::max(far_d, 1.0f);
    cam.far_plane = std::max(1000.0f, cam.distance * 4.0f);
    return cam;
}

OrbitCamera auto_frame(const fx::CheckedEffect& effect, uint64_t seed, float fov_deg, float aspect) {
    return frame_bounds(effect_bounds(effect, seed), fov_deg, aspect);
}

OrbitCamera view_camera(const fx::CheckedEffect& effect, const std::optional<CameraPose>& pose, uint64_t seed,
                        float fov_deg, float aspect) {
    if (!pose) return auto_frame(effect, seed, fov_deg, aspect);
    OrbitCamera cam;
    cam.yaw_deg = pose->yaw_deg;
    cam.pitch_deg = pose->pitch_deg;
    cam.distance = pose->distance;
    cam.fov_deg = fov_deg;
    const fx::Vec3 c = fx::view_centre(effect->cls, effect->settings);
    cam.target = glm::vec3(c.x, c.y, c.z);
    return cam;
}

}  // namespace neatfx::render
