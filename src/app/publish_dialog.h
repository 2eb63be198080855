// The Publish dialog: the selected candidate to a gallery server (neatfx serve) with a title
// (its name, else its caption's words), the server, the publishing token (hidden) and "Branch
// of", the gallery id of its nearest ancestor opened from the gallery or published in this run
// (gallery_links.h; the designer may clear it). It stays open while the publish runs in the
// background, closes when the server took it, and keeps every field when it did not.
#pragma once

#include "app/actions.h"
#include "app/gallery_links.h"
#include "app/preferences.h"
#include "app/probe.h"
#include "gallery/record.h"
#include "iec/session.h"

namespace neatfx::app {

/// Every candidate's lineage parents across the session's generations.
LineageParents session_lineage(const iec::Session& session);

struct PublishDialog {
    bool open = false;  ///< the popup opens next frame
    int slot = -1;      ///< the candidate it publishes
    char title[gallery::kMaxTitleBytes + 1] = "";
    char server[kMaxGalleryField + 1] = "";
    char token[kMaxGalleryField + 1] = "";
    char branch_of[32] = "";
    int waiting_for = 0;  ///< the View::publish_count whose answer the dialog waits for; 0: none
    std::string failed;   ///< the last answer's failure, shown in the dialog

    /// The toolbar's button and Ctrl+P: the dialog opens next frame on the selected candidate.
    void Request(const iec::Session& session, const View& view, Actions& act);
    /// The popup (every frame, after the rest of the UI).
    void Draw(const View& view, Actions& act, Probe& probe);
};

}  // namespace neatfx::app
