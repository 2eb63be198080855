// The history panel: every generation of the session's tree, indented by lineage (an edit one
// step in under the generation it changed), the current one highlighted, each row its label and
// what it holds (selection, stars by name, branches); picking one goes to it (go_to, which leaves
// zoom), and a new generation from there branches.
#pragma once

#include "app/actions.h"

namespace neatfx::app {

struct HistoryPanel {
    bool follow_current = true;  ///< scroll to the current generation when it changes
    int last_current = -1;
    void Draw(const iec::Session& session, Actions& act);
};

}  // namespace neatfx::app
