/// Building, stepping and drawing the nine candidate systems (candidates.h).
#include "app/candidates.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

#include <epoxy/gl.h>

#include "app/words.h"
#include "evo/descriptor.h"
#include "io/effect_file.h"
#include "render/framing.h"
#include "render/offscreen.h"

namespace neatfx::app {

float fitted_grid_spacing(float distance) {
    const float want = std::max(distance, 1e-3f) / 6.0f;
    const float decade = std::pow(10.0f, std::floor(std::log10(want)));
    for (float m : {1.0f, 2.0f, 5.0f})
        if (m * decade >= want * 0.7f) return m * decade;
    return 10.0f * decade;
}

fx::System warmed_system(const fx::CheckedEffect& effect) {
    fx::System system(effect, kCandidateSeed);
    const uint64_t warm = render::steps_for_time(kWarmupSeconds);
    while (system.steps() < warm) system.step_fixed();
    return system;
}

int Candidates::sync(const iec::Session& session) {
    std::vector<int> changed;
    std::array<std::string, iec::kCandidates> keys;
    for (int slot = 0; slot < iec::kCandidates; ++slot) {
        keys[static_cast<size_t>(slot)] = io::effect_to_json(session.candidate(slot)).dump();
        if (keys[static_cast<size_t>(slot)] != views_[static_cast<size_t>(slot)].key) changed.push_back(slot);
    }
    if (changed.empty()) return 0;
    // Build, warm up and frame the changed slots in parallel: they are independent.
    pool_->run(changed.size(), [&](size_t task, size_t) {
        const int slot = changed[task];
        CandidateView& v = views_[static_cast<size_t>(slot)];
        const fx::CheckedEffect& effect = session.candidate(slot).effect;
        v.key = keys[static_cast<size_t>(slot)];
        v.error.clear();
        try {
            v.system.emplace(warmed_system(effect));
            v.own = render::effect_bounds(effect, kCandidateSeed);
            v.framed = v.own;
            v.look = look_words(evo::describe(effect), effect->cls);
        } catch (const std::exception& e) {
            v.system.reset();
            v.look.clear();
            v.error = e.what();
        }
    });
    return static_cast<int>(changed.size());
}

void Candidates::apply_framing(bool shared) {
    std::vector<render::Bounds> own;
    for (const auto& v : views_) own.push_back(v.own);
    const render::Bounds nine = render::bounds_union(own);
    for (auto& v : views_) v.framed = shared ? nine : v.own;
}

namespace {

/// Steps `gpu` until it reaches `seconds`, at most a quarter second of steps per call (as a
/// slow frame of the CPU path does not catch up without bound).
void advance_gpu(render::GpuSystem& gpu, double seconds) {
    const uint64_t until = render::steps_for_time(seconds);
    for (int n = 0; gpu.steps() < until && n < 15; ++n) gpu.step_fixed();
}

}  // namespace

void Candidates::use_gpu(const iec::Session& session, bool on) {
    for (int slot = 0; slot < iec::kCandidates; ++slot) {
        CandidateView& v = views_[static_cast<size_t>(slot)];
        // The GPU compute step runs the classes the generated code runs whole (generic).
        const bool wanted = on && v.system && v.system->class_info().engine_refusal.empty();
        if (!wanted) {
            v.gpu.reset();
            v.gpu_key.clear();
            v.gpu_error.clear();
            continue;
        }
        if (v.gpu_key == v.key) continue;  // made (or refused) for this effect already
        v.gpu.reset();
        v.gpu_key = v.key;
        v.gpu_error.clear();
        v.gpu = render::GpuSystem::create(session.candidate(slot).effect, static_cast<uint32_t>(kCandidateSeed), &v.gpu_error);
        v.gpu_clock = kWarmupSeconds;
        if (v.gpu) {
            while (v.gpu->steps() < render::steps_for_time(kWarmupSeconds)) v.gpu->step_fixed();
        }
    }
}

void Candidates::step(double dt) {
    std::array<fx::System*, iec::kCandidates> live{};
    size_t n = 0;
    for (auto& v : views_) {
        if (v.gpu) {
            v.gpu_clock = std::max(v.gpu_clock, v.gpu->time()) + std::max(dt, 0.0);
            advance_gpu(*v.gpu, v.gpu_clock);
        } else if (v.system) {
            live[n++] = &*v.system;
        }
    }
    fx::step_systems(std::span<fx::System* const>(live.data(), n), dt, pool_);
}

void Candidates::step_fixed() {
    for (auto& v : views_) {
        if (v.gpu) {
            v.gpu->step_fixed();
            v.gpu_clock = v.gpu->time();
        } else if (v.system) {
            v.system->step_fixed(pool_);
        }
    }
}

void Candidates::restart() {
    for (auto& v : views_) {
        if (v.system) v.system->restart(kCandidateSeed);
        if (v.gpu) {  // a new one at time 0: a GpuSystem cannot rewind
            const fx::CheckedEffect effect = v.gpu->effect();
            v.gpu.reset();
            v.gpu = render::GpuSystem::create(effect, static_cast<uint32_t>(kCandidateSeed), &v.gpu_error);
            v.gpu_clock = 0.0;
        }
    }
}

unsigned Candidates::render(int slot, int width, int height, const glm::vec4& background,
                            const render::RenderStyle& style, render::Renderer& renderer, render::RenderTarget* into,
                            const render::OrbitCamera* camera) {
    CandidateView& v = views_[static_cast<size_t>(slot)];
    render::RenderTarget& target = into != nullptr ? *into : v.target;
    if (!target.resize(std::clamp(width, 1, 4096), std::clamp(height, 1, 4096))) return 0;
    target.bind();
    renderer.clear(background);
    if (v.system) {
        if (camera == nullptr) v.camera = render::frame_bounds(v.framed, render::kDefaultFovDeg, float(target.width()) / float(std::max(target.height(), 1)));
        const render::OrbitCamera& cam = camera != nullptr ? *camera : v.camera;
        render::RenderStyle st = style;
        if (st.grid_spacing <= 0.0f) st.grid_spacing = fitted_grid_spacing(cam.distance);
        if (v.gpu) {
            renderer.draw(*v.gpu, cam, st, target.width(), target.height());
        } else {
            renderer.draw(*v.system, cam, st, target.width(), target.height());
        }
    }
    render::RenderTarget::unbind();
    return target.texture();
}

int Candidates::gpu_count() const {
    return static_cast<int>(std::count_if(views_.begin(), views_.end(), [](const CandidateView& v) { return v.gpu.has_value(); }));
}

size_t Candidates::particle_count() const {
    size_t n = 0;
    for (const auto& v : views_) {
        if (v.system && !v.gpu) n += v.system->count();
    }
    return n;
}

}  // namespace neatfx::app
