// Small still pictures of effects, for the history tree, the file browser and the library: an
// effect (known by its JSON text) is run kWarmupSeconds like a grid cell, framed as the grid
// frames it, and drawn once into a small texture. Asked-for pictures wait their turn and are
// drawn a few per frame, so the window keeps its frame rate; past a cap the least recently
// asked-for are dropped. Effect files are read for it a few per frame, each once.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

#include "evo/asset.h"
#include "render/render_target.h"
#include "render/renderer.h"

namespace neatfx::app {

class Thumbnails {
public:
    static constexpr int kPixels = 56;      ///< width and height of a thumbnail
    static constexpr size_t kCapacity = 200;  ///< thumbnails kept (about 2.5 MB of textures)

    /// The GL texture of `effect`'s thumbnail, or 0 until it is drawn (it is queued).
    unsigned get(const evo::EffectAsset& effect);
    /// The thumbnail of the effect file at `path`, or 0 until it is read and drawn, or when it
    /// cannot be read (then `*unreadable` is set).
    unsigned file(const std::filesystem::path& path, bool* unreadable = nullptr);
    /// Draws up to `budget` queued thumbnails over `background`; returns how many it drew.
    int draw_queued(render::Renderer& renderer, const glm::vec4& background, const render::RenderStyle& style,
                    int budget);
    size_t queued() const { return queue_.size(); }

private:
    struct Entry {
        evo::EffectAsset effect;
        render::RenderTarget target;
        bool drawn = false;
        uint64_t used = 0;  ///< the clock when last asked for
    };
    void drop_least_used();
    static constexpr int kReadsPerFrame = 4;
    static constexpr size_t kMaxFiles = 400;  ///< files kept read (the rest show no picture)
    std::map<std::string, std::optional<evo::EffectAsset>> files_;  // by path and time written; nullopt: unreadable
    int reads_left_ = kReadsPerFrame;  // this frame's
    std::unordered_map<std::string, Entry> entries_;  // by the effect's JSON text
    std::deque<std::string> queue_;
    uint64_t clock_ = 0;
};

}  // namespace neatfx::app
