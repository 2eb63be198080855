/// Building, stepping and drawing the nine candidate systems (candidates.h).
#include "app/candidates.h"

#include <exception>
#include <vector>

#include <epoxy/gl.h>

#include "io/effect_file.h"
#include "render/offscreen.h"

namespace neatfx::app {

namespace {

/// Field of view of every candidate camera, degrees.
constexpr float kFov = 45.0f;

}  // namespace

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
            v.system.emplace(effect, kCandidateSeed);
            const uint64_t warm = render::steps_for_time(kWarmupSeconds);
            while (v.system->steps() < warm) v.system->step_fixed();
            v.home = render::auto_frame(effect, kCandidateSeed, kFov, kCellAspect);
            v.camera = v.home;
        } catch (const std::exception& e) {
            v.system.reset();
            v.error = e.what();
        }
    });
    return static_cast<int>(changed.size());
}

void Candidates::step(double dt) {
    std::array<fx::System*, iec::kCandidates> live{};
    size_t n = 0;
    for (auto& v : views_) {
        if (v.system) live[n++] = &*v.system;
    }
    fx::step_systems(std::span<fx::System* const>(live.data(), n), dt, pool_);
}

void Candidates::step_fixed() {
    for (auto& v : views_) {
        if (v.system) v.system->step_fixed(pool_);
    }
}

void Candidates::restart() {
    for (auto& v : views_) {
        if (v.system) v.system->restart(kCandidateSeed);
    }
}

unsigned Candidates::render(int slot, int width, int height, const glm::vec4& background,
                            const render::RenderStyle& style, render::Renderer& renderer, GlTarget* into,
                            const render::OrbitCamera* camera) {
    CandidateView& v = views_[static_cast<size_t>(slot)];
    GlTarget& target = into != nullptr ? *into : v.target;
    if (!target.ensure(width, height)) return 0;
    target.bind();
    renderer.clear(background);
    if (v.system) {
        renderer.draw(*v.system, camera != nullptr ? *camera : v.camera, style, target.width(), target.height());
    }
    GlTarget::unbind();
    return target.texture();
}

size_t Candidates::particle_count() const {
    size_t n = 0;
    for (const auto& v : views_) {
        if (v.system) n += v.system->count();
    }
    return n;
}

}  // namespace neatfx::app
