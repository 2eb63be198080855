// The live WebGL 2 preview of one effect, as data for the page's runtime (web/preview.js): the
// generated GLSL ES step shader (shader/ webgl back end), the renderer's own billboard, mesh and
// tone shaders in GLSL ES, the emission settings, the beams' drawing constants, and the camera that
// neatfx render frames the effect with (render/framing.h), computed here so the page and `neatfx
// render` see the same view.
#pragma once

#include <cstdint>
#include <string>

#include "fx/effect.h"

namespace neatfx::web {

/// The most element records (particles, beam control points, plane corners) a page simulates; an
/// effect allowing more is previewed with as many owners as fit (the page says so).
inline constexpr uint32_t kMaxPreviewParticles = 1u << 18;
/// The most records a page keeps, trail rows included (64 bytes each: 64 MiB): a long trail lowers
/// the particles the page simulates.
inline constexpr uint32_t kMaxPreviewRecords = 1u << 20;

/// Seconds of darkness before an effect that emits once (a single burst) is shown again.
inline constexpr double kRestartPause = 0.5;

struct PreviewOptions {
    int width = 512;    ///< canvas pixels, as neatfx render's default --size
    int height = 512;
    uint32_t seed = 1;  ///< the framing run's seed (neatfx render's --seed) and the spawn draws'
};

/// What a page shows for an effect: the preview's data, or why there is none.
struct Preview {
    std::string data_json;    ///< the runtime's data (a JSON object); empty when unsupported
    std::string unsupported;  ///< shader::unsupported(effect, WebGl): what WebGL 2 cannot show
    int width = 0, height = 0;
};

/// The preview of `effect`. Never throws for an effect the WebGL back end refuses: the reason is in
/// `unsupported` (the page then shows the server's GIF). Costs one framing run (render/framing.h).
Preview make_preview(const fx::CheckedEffect& effect, const PreviewOptions& options = {});

}  // namespace neatfx::web
