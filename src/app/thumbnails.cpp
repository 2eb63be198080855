/// Drawing and keeping the thumbnails (thumbnails.h).
#include "app/thumbnails.h"

#include <algorithm>
#include <exception>
#include <system_error>

#include "app/candidates.h"
#include "io/effect_file.h"
#include "render/framing.h"
#include "render/offscreen.h"

namespace neatfx::app {

unsigned Thumbnails::get(const evo::EffectAsset& effect) {
    std::string key = io::effect_to_json(effect).dump();
    auto it = entries_.find(key);
    if (it == entries_.end()) {
        if (entries_.size() >= kCapacity) drop_least_used();
        queue_.push_back(key);
        it = entries_.emplace(std::move(key), Entry{effect, {}, false, 0}).first;
    }
    it->second.used = ++clock_;
    return it->second.drawn ? it->second.target.texture() : 0;
}

unsigned Thumbnails::file(const std::filesystem::path& path, bool* unreadable) {
    std::error_code ec;
    const auto stamp = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
    const std::string key = path.string() + "\n" + std::to_string(stamp);  // a rewritten file is read again
    auto it = files_.find(key);
    if (it == files_.end()) {
        if (reads_left_ <= 0 || files_.size() >= kMaxFiles) return 0;
        --reads_left_;
        std::optional<evo::EffectAsset> asset;
        try {
            asset = io::load_effect(path);
        } catch (const std::exception&) {
            // Not an effect neatfx can read: no picture (opening it says why).
        }
        it = files_.emplace(key, std::move(asset)).first;
    }
    if (unreadable != nullptr) *unreadable = !it->second;
    return it->second ? get(*it->second) : 0;
}

int Thumbnails::draw_queued(render::Renderer& renderer, const glm::vec4& background, const render::RenderStyle& style,
                            int budget) {
    reads_left_ = kReadsPerFrame;
    int drawn = 0;
    while (drawn < budget && !queue_.empty()) {
        const std::string key = std::move(queue_.front());
        queue_.pop_front();
        auto it = entries_.find(key);
        if (it == entries_.end()) continue;  // dropped while it waited
        Entry& e = it->second;
        if (!e.target.resize(kPixels, kPixels)) continue;
        e.target.bind();
        renderer.clear(background);
        try {
            const fx::System system = warmed_system(e.effect.effect);
            render::RenderStyle st = style;
            st.ground_grid = false;  // too small to read; the effect alone
            renderer.draw(system, render::auto_frame(e.effect.effect, kCandidateSeed, render::kDefaultFovDeg, 1.0f), st, kPixels, kPixels);
        } catch (const std::exception&) {
            // An effect that cannot run keeps the plain background, as its grid cell shows an error.
        }
        render::RenderTarget::unbind();
        e.drawn = true;
        ++drawn;
    }
    return drawn;
}

void Thumbnails::drop_least_used() {
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const auto& a, const auto& b) { return a.second.used < b.second.used; });
    if (oldest != entries_.end()) entries_.erase(oldest);
}

}  // namespace neatfx::app
