// The history panel: every generation of the session's tree, indented by lineage, the current
// one highlighted; picking one goes to it (go_to), and a new generation from there branches.
#pragma once

#include "app/actions.h"

namespace neatfx::app {

struct HistoryPanel {
    bool follow_current = true;  ///< scroll to the current generation when it changes
    int last_current = -1;
    void Draw(const iec::Session& session, Actions& act);
};

}  // namespace neatfx::app
