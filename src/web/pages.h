// The gallery's web pages as complete HTML documents: the gallery list (newest or top, paged), one
// page per effect (its live WebGL 2 preview, lineage, children, the Branch download, its rating),
// and the standalone page of `neatfx export webgl`. Every stored text goes through escape_html and
// every id through checked_id (web/html.h). The server (server/) maps its routes onto these.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "gallery/record.h"
#include "web/preview.h"

namespace neatfx::web {

/// Where the server serves asset(NAME) (web/assets.h): "/assets/NAME".
inline constexpr std::string_view kAssetPrefix = "/assets/";

/// One page of the gallery list.
struct GalleryQuery {
    std::string sort = "new";  ///< "new" (newest first) or "top" (best rated first)
    int64_t offset = 0;        ///< records skipped, >= 0
    int limit = 24;            ///< records per page, 1..100
};

/// The gallery page `/`: `items` (the store's list for `query`) as links to /effects/ID, each with
/// the server's GIF, title, author, class and rating; links to sort new | top and to the previous
/// and (when `has_more`) next page. Throws PageError for a bad query or an invalid id.
std::string gallery_page(std::span<const gallery::EffectRecord> items, const GalleryQuery& query, bool has_more);

/// The effect page `/effects/ID`: title, author, class, rating, the live preview (or, where
/// `preview.unsupported` says WebGL 2 cannot show it, that reason and the server's GIF), the
/// parents, the lineage `ancestors` (oldest first, as /api/effects/ID/lineage gives it) ending at
/// this effect, its `children`, and "Branch in neatfx" (the file, /api/effects/ID, downloaded as
/// TITLE-ID.neatfx). Throws PageError for an invalid id anywhere.
std::string effect_page(const gallery::EffectRecord& effect, std::span<const gallery::EffectRecord> ancestors,
                        std::span<const gallery::EffectRecord> children, const Preview& preview);

/// The page `neatfx export webgl` writes: the live preview of one effect titled `title`, with its
/// assets beside it (relative links). Throws PageError when the preview is unsupported.
std::string standalone_page(std::string_view title, const Preview& preview);

}  // namespace neatfx::web
