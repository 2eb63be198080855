// The toolbar: New generation, Reset (and the class arrow), Undo, Redo, Save, Open, Export, Publish,
// Play/Pause, Step, Restart, speed, Zoom, View, help; then the steering row: change size,
// fine-tune, More like this, Surprise me. Its buttons open the dialogs (dialogs.h).
#pragma once

#include "app/actions.h"
#include "app/dialogs.h"
#include "app/probe.h"

namespace neatfx::app {

struct SettingsPanel;

struct Toolbar {
    void Draw(const iec::Session& session, const View& view, Actions& act, Dialogs& dialogs, Probe& probe);

private:
    void DrawSteering(const iec::Session& session, Actions& act);
    /// The View button's menu: floor grid, background, glow, shared camera, smoothness.
    void DrawViewMenu(const View& view, Actions& act, Probe& probe);
};

}  // namespace neatfx::app
