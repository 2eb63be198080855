// The Gallery tab: a gallery server's effects (neatfx serve), newest or top rated, a page at a
// time, each with its title, author, class, rating and a thumbnail drawn here from its fetched
// file; "Open as a seed" opens one as the Library does, and remembers its gallery id for
// Publish's "Branch of". A page (the list and at most kPageSize files, each size-capped and read
// by the strict loader) is fetched on a thread of its own, so the window never waits on the network.
#pragma once

#include <cstddef>
#include <cstdint>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "app/actions.h"
#include "app/probe.h"
#include "app/thumbnails.h"
#include "evo/asset.h"
#include "gallery/record.h"
#include "gallery/repository.h"

namespace neatfx::app {

/// One listed effect: what the list said, and its file (or why it could not be had).
struct GalleryEntry {
    gallery::EffectRecord record;
    std::optional<evo::EffectAsset> effect;
    std::string error;
};

/// A page of the gallery as fetched; `error` says why there is none.
struct GalleryPage {
    std::string server;
    gallery::Sort sort = gallery::Sort::New;
    int64_t offset = 0;
    std::vector<GalleryEntry> entries;
    bool more = false;  ///< the server has effects past this page
    std::string error;
};

/// Lists `limit` effects from `offset` and fetches each one's file (blocking: run it off the
/// window's thread); after a file the server did not answer for (a timeout, a dropped
/// connection), the rest are not asked for, so a stalled server costs at most two of the
/// client's timeouts. Never throws.
GalleryPage fetch_gallery_page(const std::string& server, gallery::Sort sort, int64_t offset, size_t limit);

struct GalleryPanel {
    static constexpr size_t kPageSize = 24;  ///< effects (and files fetched) a page
    std::string server;                      ///< the address typed; the preferences' at first
    bool server_set = false;
    gallery::Sort sort = gallery::Sort::New;
    int64_t offset = 0;
    std::future<GalleryPage> job;  ///< the page being fetched, if any
    std::optional<GalleryPage> page;
    /// The first look at the tab lists the gallery of the preferences' address, if it has one;
    /// an address typed later is asked for only by Refresh or Enter.
    bool list_first_look = false;

    void Draw(const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe);

private:
    void fetch(const View& view, Actions& act);
};

}  // namespace neatfx::app
