// The settings panel. Effect: the genes of the selected candidate (or the zoomed one, or all nine
// with "Apply to all nine") through Session::edit_candidates, each target keeping its other genes
// and the genes set by hand pinned (a pin beside each; a click unpins), then the fields shared by
// all nine through Session::set_settings; every field from the schema table. Evolution: how
// offspring are made. Edits commit when the control is released (one drag, one undo step).
#pragma once

#include <string>
#include <vector>

#include "app/actions.h"
#include "app/number_field.h"
#include "app/probe.h"
#include "fx/settings.h"
#include "iec/session.h"

namespace neatfx::app {

struct SettingsPanel {
    fx::EffectSettings genes;  ///< draft: the shown candidate's settings
    fx::EffectSettings fixed;  ///< draft: the settings shared by all nine
    iec::EvolutionSettings evo_draft;
    bool all_nine = false;     ///< gene edits go to all nine candidates
    std::string note, note_key;  ///< the last explanation and the field it belongs to
    std::string last_note;       ///< the last explanation, kept after it fades (tests)
    double note_until = 0.0;
    NumberTyping typing;         ///< the number field being typed into (number_field.h)
    void Draw(const iec::Session& session, const View& view, Actions& act, Probe& probe);
    void DrawEvolution(const iec::Session& session, Actions& act);
    /// The candidates a gene edit changes now (slots, ascending for all nine, else in
    /// selection order); empty when nothing is selected and all_nine is off.
    std::vector<int> targets(const iec::Session& session, const View& view) const;
    /// The four classes as selectables inside an open combo or menu, `current` marked; picking
    /// another is Actions::reset_as. Their rectangles go to the probe as "fields/class_NAME".
    static void ClassChoices(Actions& act, Probe& probe, fx::EffectClass current);
};

}  // namespace neatfx::app
