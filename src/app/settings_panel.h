// The settings panel: the class for resets, every effect setting of the schema table
// (fx/settings_schema.h) grouped as the table groups them, the evolution settings and the view.
// Edits go to a draft and commit when an item is released: one drag, one change, one autosave.
#pragma once

#include "fx/settings.h"
#include "iec/session.h"

namespace neatfx::app {

class App;

struct SettingsPanel {
    fx::EffectSettings draft;
    iec::EvolutionSettings evo_draft;
    bool editing = false;  ///< an item of this panel is being dragged/typed in
    void Draw(App& app);
    void DrawEvolution(App& app);
};

}  // namespace neatfx::app
