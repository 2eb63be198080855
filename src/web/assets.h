// The fixed set of files the gallery pages load besides themselves: the preview runtime
// (preview.js and mesh.js, its beams' and planes' geometry), the stylesheet (style.css), kept as
// real files in src/web/ and embedded at build time, and the glow sprite (glow.png,
// render::glow_image). Nothing else is ever served.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fx/effect.h"

namespace neatfx::web {

struct Asset {
    std::string_view content_type;  ///< "text/javascript; charset=utf-8", ...
    std::string_view bytes;         ///< lives as long as the program
};

/// The asset called `name` ("preview.js", "mesh.js", "style.css", "glow.png"), nullopt for any
/// other name.
std::optional<Asset> asset(std::string_view name);

/// The names asset() knows.
std::vector<std::string_view> asset_names();

/// `neatfx export webgl`: writes `folder` (made if missing)/index.html, the standalone page of
/// `effect` titled `title` (web/pages.h), and every asset beside it. Returns the files written;
/// throws PageError naming what WebGL 2 cannot show, or the folder or file that could not be written.
std::vector<std::string> write_standalone(const fx::CheckedEffect& effect, const std::string& title,
                                          const std::filesystem::path& folder, uint32_t seed);

}  // namespace neatfx::web
