#include "render/offscreen.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/framing.h"

namespace neatfx::render {

uint64_t steps_for_time(double seconds) {
    if (!(seconds > 0.0)) return 0;
    return static_cast<uint64_t>(std::llround(std::min(seconds, 1e7) / fx::kFixedStep));
}

std::optional<OffscreenEffect> OffscreenEffect::create(const fx::CheckedEffect& effect,
                                                       const FrameOptions& options,
                                                       Renderer& renderer, std::string* error) {
    auto target = RenderTarget::create(options.width, options.height, options.samples, error);
    if (!target) return std::nullopt;
    OffscreenEffect view(effect, options, renderer, std::move(*target));
    if (!view.restart(error)) return std::nullopt;
    return view;
}

bool OffscreenEffect::restart(std::string* error) {
    if (!options_.gpu) {
        system_.emplace(effect_, options_.seed);
        return true;
    }
    gpu_.reset();  // its buffers go before the new ones are made
    gpu_ = GpuSystem::create(effect_, static_cast<uint32_t>(options_.seed), error);
    return gpu_.has_value();
}

OffscreenEffect::OffscreenEffect(const fx::CheckedEffect& effect, const FrameOptions& options,
                                 Renderer& renderer, RenderTarget target)
    : effect_(effect), options_(options), renderer_(&renderer), target_(std::move(target)) {
    camera_ = view_camera(effect_, options_.camera, options_.seed, options_.fov_deg,
                          float(options_.width) / float(std::max(options_.height, 1)));
    camera_.far_plane = std::max(1000.0f, camera_.distance * 4.0f);
}

void OffscreenEffect::advance_to(double seconds) {
    const uint64_t steps = steps_for_time(seconds);
    if (gpu_) {
        if (gpu_->steps() > steps && !restart(nullptr)) return;  // frame_at then draws none
        while (gpu_->steps() < steps) gpu_->step_fixed();
        return;
    }
    if (system_->steps() > steps) system_.emplace(effect_, options_.seed);
    while (system_->steps() < steps) system_->step_fixed();
}

Image OffscreenEffect::frame_at(double seconds) {
    advance_to(seconds);
    target_.bind();
    renderer_->clear(options_.background);
    if (gpu_) {
        renderer_->draw(*gpu_, camera_, options_.style, target_.width(), target_.height());
    } else if (system_) {
        renderer_->draw(*system_, camera_, options_.style, target_.width(), target_.height());
    }
    return target_.read();
}

}  // namespace neatfx::render
