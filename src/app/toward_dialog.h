// The Evolve toward dialog (a target: the selected candidate, a star, or an effect or clip file
// with the clip's camera, framed automatically or typed; a budget in seconds) and the running
// search's progress bar with its Cancel button in the status bar.
#pragma once

#include <string>

#include "app/actions.h"
#include "app/probe.h"

namespace neatfx::app {

/// The budgets the dialog offers, seconds.
inline constexpr int kTowardBudgets[] = {2, 5, 10, 30, 60};

struct TowardDialog {
    bool open = false;  ///< the popup opens next frame
    TowardTarget::Kind kind = TowardTarget::Kind::Candidate;
    int star = 0;       ///< index into the session's favourites
    int seconds = 10;   ///< one of kTowardBudgets
    char path[1024] = "";
    bool typed_camera = false;  ///< a clip's camera typed below, else framed automatically
    char camera[64] = "";       ///< "yaw,pitch,dist" as neatfx render --camera takes it

    /// The toolbar's button: the dialog opens next frame, on the selected candidate when there
    /// is one, else on the first star, else on a file.
    void Request(const iec::Session& session, const View& view, Actions& act);
    /// The popup (every frame, after the rest of the UI).
    void Draw(const iec::Session& session, const View& view, Actions& act, Probe& probe);
    /// The running search's target, count and progress bar (its share of the budget), and Cancel.
    static void DrawProgress(const View& view, Actions& act, Probe& probe);
};

}  // namespace neatfx::app
