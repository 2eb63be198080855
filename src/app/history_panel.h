// The history panel: the session's generations as a tree of thumbnails (history_tree.h), one node
// per bred generation with its edits folded in and not counted, branches one level in, the
// current path drawn in the accent colour, stars shown by name. A click goes to a node (its last
// edit) and leaves zoom; a right click lists the node's edits to go to one of them.
#pragma once

#include "app/actions.h"
#include "app/probe.h"
#include "app/thumbnails.h"

namespace neatfx::app {

struct HistoryPanel {
    bool follow_current = true;  ///< scroll to the current generation when it changes
    int last_current = -1;
    void Draw(const iec::Session& session, Actions& act, Thumbnails& thumbnails, Probe& probe);
};

}  // namespace neatfx::app
