// The file browser of the Open and Save dialogs: the recent folders, the folder shown (with Up
// and the effects folder), a filter, then its folders and .neatfx effects, each effect with its
// thumbnail. A click on a folder enters it; a click on an effect picks it, a double click picks
// and confirms. The listing is re-read when the folder or the filter changes, and every 2 s.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/folder_listing.h"
#include "app/probe.h"
#include "app/thumbnails.h"

namespace neatfx::app {

struct FileBrowser {
    std::filesystem::path folder;  ///< the folder shown
    char filter[128] = "";
    FolderListing listing;
    std::string listed_filter;
    double listed_at = -1.0;

    struct Pick {
        std::filesystem::path path;  ///< the effect clicked this frame (empty: none)
        bool confirm = false;        ///< double-clicked
    };
    /// Draws the browser in a child of `height` pixels; `home` is the effects folder.
    Pick Draw(const std::vector<std::string>& recent, const std::filesystem::path& home, float height,
              Thumbnails& thumbnails, Probe& probe, double now);

private:
    void go(const std::filesystem::path& to);
};

}  // namespace neatfx::app
