// The Library tab: effects to start from, each with its thumbnail: the presets (the presets
// folder: $NEATFX_PRESETS_DIR, else the one neatfx was built with), the session's stars and the
// effects opened or saved recently. A click opens one as the seed of a new generation (slot 1 it,
// eight mutants of it), as Open does; the presets are re-listed every few seconds.
#pragma once

#include <filesystem>
#include <string>

#include "app/actions.h"
#include "app/folder_listing.h"
#include "app/probe.h"
#include "app/thumbnails.h"

namespace neatfx::app {

/// One row of an effect list (the Library's, the Gallery's): the thumbnail `tex` (0: a plain
/// square), `title` and `detail` beside it, `tip` on hover; registered as `probe_id`; true when clicked.
bool library_row(const char* id, unsigned tex, const std::string& title, const std::string& detail, const char* tip,
                 Probe& probe, const std::string& probe_id);

/// The presets folder (see above).
std::filesystem::path presets_folder();

struct LibraryPanel {
    FolderListing presets;
    double listed_at = -1.0;
    void Draw(const iec::Session& session, const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe);
};

}  // namespace neatfx::app
