// The settings panel: the class picker for resets, the session's effect settings (particles,
// emission, time to live, speed S, generation shape and size, look, class-specific fields), the
// evolution settings (mutation strength, structural rates, allowed activations, refine mode,
// keep parent) and the view (background). Edits go to a draft and are committed to the session
// when an item is released (IsItemDeactivatedAfterEdit), so one slider drag is one change and one
// autosave.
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
