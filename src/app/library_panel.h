// The Library tab: effects to start from, each with its thumbnail: the presets (the presets
// folder: $NEATFX_PRESETS_DIR, else the one neatfx was built with), the session's stars and the
// effects opened or saved recently. A click opens one as the seed of a new generation (slot 1 it,
// eight mutants of it), as Open does; the presets are re-listed every few seconds.
#pragma once

#include <filesystem>

#include "app/actions.h"
#include "app/folder_listing.h"
#include "app/probe.h"
#include "app/thumbnails.h"

namespace neatfx::app {

/// The presets folder (see above).
std::filesystem::path presets_folder();

struct LibraryPanel {
    FolderListing presets;
    double listed_at = -1.0;
    void Draw(const iec::Session& session, const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe);
};

}  // namespace neatfx::app
