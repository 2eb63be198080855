/// The settings panel: a candidate's genes, the shared settings, evolution (settings_panel.h).
#include "app/settings_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/number_field.h"
#include "app/settings_edit.h"
#include "app/style.h"
#include "app/words.h"
#include "evo/genes.h"
#include "evo/pins.h"
#include "fx/settings_schema.h"
#include "neat/activation.h"

namespace neatfx::app {

namespace {

/// How long an explanation stays next to its field, seconds.
constexpr double kNoteSeconds = 12.0;

void heading(const char* text) {
    ImGui::Spacing();
    ImGui::PushFont(bold_font());
    ImGui::TextColored(kColourAccent, "%s", text);
    ImGui::PopFont();
    ImGui::Separator();
}

void tip(const std::string& text) {
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", text.c_str());
}

/// The field's tooltip: its sentence, unit and range from the schema, and whom it changes.
std::string field_tip(const fx::SettingField& f, bool gene) {
    std::string t(f.tooltip);
    if (f.type == fx::FieldType::Count || f.type == fx::FieldType::Number) {
        t += "\n" + format_value(f, f.lo) + " to " + format_value(f, f.hi);
        t += "\nDrag to change, or click and type a number (Enter to apply, Esc to cancel).";
    }
    t += gene ? "\nEach candidate has its own; offspring inherit it and sometimes vary it.\n"
                "Setting it by hand pins it: offspring then keep your value."
              : "\nThe same for all nine and for the next reset.";
    return t;
}

struct FieldEdit {
    bool done = false;
    std::string note;
};

/// One schema field as its control.
FieldEdit field_widget(NumberTyping& typing, Probe& probe, const fx::SettingField& f, fx::EffectSettings& s, bool gene) {
    const std::string label(f.label);
    FieldEdit e;
    switch (f.type) {
        case fx::FieldType::Count:
        case fx::FieldType::Number: {
            double v = fx::field_value(s, f);
            const std::string format(f.format.empty() ? "%.3f" : f.format);
            const NumberResult r = number_field(typing, label.c_str(), v, f.lo, std::min(f.hi, 2e9), f.ui_step,
                                                format.c_str(), f.type == fx::FieldType::Count);
            if (r.changed) fx::set_field_value(s, f, v);
            e.done = r.done;
            e.note = r.note;
            break;
        }
        case fx::FieldType::Flag: e.done = ImGui::Checkbox(label.c_str(), &(s.*f.flag)); break;
        case fx::FieldType::Choice: {
            const int current = f.get_choice(s);
            if (ImGui::BeginCombo(label.c_str(), spaced(f.choices[static_cast<size_t>(current)]).c_str())) {
                for (size_t i = 0; i < f.choices.size(); ++i) {
                    if (ImGui::Selectable(spaced(f.choices[i]).c_str(), static_cast<int>(i) == current)) {
                        f.set_choice(s, static_cast<int>(i));
                        e.done = true;
                    }
                    probe.rect("choices/" + std::string(f.key) + "/" + std::string(f.choices[i]), last_item_rect());
                }
                ImGui::EndCombo();
            }
            break;
        }
        case fx::FieldType::Text: {
            char buf[512];
            std::snprintf(buf, sizeof buf, "%s", (s.*f.text).c_str());
            if (ImGui::InputTextWithHint(label.c_str(), "built-in glow", buf, sizeof buf)) s.*f.text = buf;
            e.done = ImGui::IsItemDeactivatedAfterEdit();
            break;
        }
    }
    probe.rect("fields/" + std::string(f.key), last_item_rect());
    tip(field_tip(f, gene));
    return e;
}

/// The gutter beside a gene: a pin when `pin` is set (a click takes it off: true), else blank
/// space of the same width, so the fields stay in line.
bool pin_marker(const fx::SettingField& f, const evo::Pin* pin, const fx::EffectSettings& shown, int shown_slot,
                Probe& probe) {
    const float h = ImGui::GetFrameHeight(), w = h * 0.75f;
    if (pin == nullptr) {
        ImGui::Dummy(ImVec2(w, h));
        ImGui::SameLine();
        return false;
    }
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const bool clicked = ImGui::InvisibleButton("##pin", ImVec2(w, h));
    probe.rect("pin_markers/" + std::string(f.key), last_item_rect());
    // A drawing pin: a round head on a short needle, brighter under the pointer.
    const ImU32 colour = ImGui::GetColorU32(ImGui::IsItemHovered() ? ImVec4(1.0f, 0.9f, 0.6f, 1.0f) : kColourAccent);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 head(at.x + w * 0.5f, at.y + h * 0.36f);
    draw->AddLine(head, ImVec2(head.x, at.y + h * 0.86f), colour, 2.0f);
    draw->AddCircleFilled(head, h * 0.2f, colour);
    const std::string value = spaced(format_value(f, pin->value));
    std::string t = std::string(f.label) + " is pinned at " + value +
                    ": you set it, so every offspring (and a reset of this class) keeps it.";
    if (fx::field_value(shown, f) != pin->value)
        t += "\nCandidate " + std::to_string(shown_slot + 1) + " has " + spaced(format_value(f, fx::field_value(shown, f))) +
             "; its offspring get " + value + ".";
    if (evo::in_emission_pattern(f)) t += "\nPinned with the rest of the emission pattern.";
    tip(t + "\nClick to unpin it: offspring may vary it again (Ctrl+Z pins it back).");
    ImGui::SameLine();
    return clicked;
}

std::string slot_list(const std::vector<int>& slots) {
    std::string out;
    for (size_t i = 0; i < slots.size(); ++i) {
        if (i > 0) out += i + 1 == slots.size() ? " and " : ", ";
        out += std::to_string(slots[i] + 1);
    }
    return out;
}

std::string field_names(const std::vector<const fx::SettingField*>& fields) {
    std::string out;
    for (const auto* f : fields) out += (out.empty() ? "" : ", ") + std::string(f->label);
    return out;
}

}  // namespace

std::vector<int> SettingsPanel::targets(const iec::Session& session, const View& view) const {
    if (all_nine) return {0, 1, 2, 3, 4, 5, 6, 7, 8};
    if (view.mode == Mode::Zoom) return {view.zoom_slot};
    const auto sel = session.selection();
    return {sel.begin(), sel.end()};
}

void SettingsPanel::ClassChoices(Actions& act, Probe& probe, fx::EffectClass current) {
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        const std::string name(fx::class_name(cls));
        const bool picked = ImGui::Selectable(name.c_str(), cls == current);
        probe.rect("fields/class_" + name, last_item_rect());
        tip(std::string(class_help(cls)) + (cls == current ? "" : "\nPicking it resets the nine (Ctrl+Z goes back)."));
        if (picked && cls != current) act.reset_as(cls);
    }
}

void SettingsPanel::Draw(const iec::Session& session, const View& view, Actions& act, Probe& probe) {
    const std::vector<int> slots = targets(session, view);
    const auto sel = session.selection();
    const int shown = view.mode == Mode::Zoom ? view.zoom_slot : !sel.empty() ? sel.front() : 0;
    const fx::Effect& shown_effect = session.candidate(shown).effect.get();
    const fx::EffectClass cls = shown_effect.cls;
    // The drafts follow the session except while one of their controls is being edited.
    if (!ImGui::IsAnyItemActive() && typing.id == 0) {
        genes = shown_effect.settings;
        fixed = session.settings();
    }
    const double now = ImGui::GetTime();
    if (now > note_until) note.clear();
    ImGui::PushItemWidth(-150.0f);

    // The class: another one is a reset in it.
    if (ImGui::BeginCombo("Effect class", std::string(fx::class_name(cls)).c_str())) {
        ClassChoices(act, probe, cls);
        ImGui::EndCombo();
    }
    probe.rect("fields/class", last_item_rect());
    tip(std::string(class_help(cls)) + "\nPick another class for nine new candidates of it (Ctrl+Z goes back).");
    ImGui::Spacing();

    // Whom the edits change.
    ImGui::PushFont(bold_font());
    if (all_nine) ImGui::TextColored(kColourAccent, "Editing all nine candidates");
    else if (slots.empty()) ImGui::TextColored(kColourCaption, "No candidate selected");
    else ImGui::TextColored(kColourAccent, "Editing candidate%s %s", slots.size() > 1 ? "s" : "", slot_list(slots).c_str());
    ImGui::PopFont();
    ImGui::Checkbox("Apply to all nine", &all_nine);
    tip("Off: your changes go to the selected candidate (click one in the grid).\n"
        "On: every one of the nine gets the change; each keeps its other settings.");
    if (slots.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("Click a candidate to edit its own settings, or tick \"Apply to all nine\".");
        ImGui::PopStyleColor();
    } else if (!all_nine && slots.size() == 1) {
        ImGui::TextDisabled("showing candidate %d's values", shown + 1);
    } else {
        ImGui::TextDisabled("showing candidate %d's values; changes go to all of them", shown + 1);
    }
    // Actions that change the session wait for the end of Draw: the session's references stay valid.
    const auto pins = session.pins();
    bool clear_pins = false;
    nlohmann::json pinned = nlohmann::json::array();
    for (const evo::Pin& p : pins) pinned.push_back(std::string(p.field->key));
    probe.value("pinned", pinned);
    if (pins.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("A setting you change is pinned: offspring keep your value.");
        ImGui::PopStyleColor();
    } else {
        clear_pins = ImGui::SmallButton("Clear pins");
        probe.rect("fields/clear_pins", last_item_rect());
        tip("Unpin every setting: offspring may vary them again (Ctrl+Z pins them back).");
        ImGui::SameLine();
        ImGui::TextColored(kColourAccent, "%zu pinned: offspring keep them", pins.size());
    }

    // The genes, by schema group, then the shared fields.
    std::string done_key, unpin_key;
    auto draw_group = [&](bool gene, fx::EffectSettings& s, bool enabled) {
        for (int g = 0; g < fx::kGroupCount; ++g) {
            const auto group = static_cast<fx::Group>(g);
            bool headed = false;
            for (const fx::SettingField& f : fx::settings_schema()) {
                if (f.group != group || !f.applies_to(cls) || evo::is_gene(f) != gene) continue;
                if (!headed) heading(std::string(fx::group_name(group)).c_str());
                headed = true;
                ImGui::PushID(f.key.data(), f.key.data() + f.key.size());
                if (gene && pin_marker(f, evo::find_pin(pins, f.key), shown_effect.settings, shown, probe))
                    unpin_key = std::string(f.key);
                ImGui::BeginDisabled(!enabled);
                const FieldEdit e = field_widget(typing, probe, f, s, gene);
                ImGui::EndDisabled();
                ImGui::PopID();
                if (e.done) done_key = std::string(f.key);
                if (!e.note.empty()) {
                    note = std::string(f.label) + ": " + e.note + ".";
                    note_key = std::string(f.key);
                    note_until = now + kNoteSeconds;
                }
                if (note_key == f.key && !note.empty()) {
                    ImGui::PushStyleColor(ImGuiCol_Text, kColourError);
                    ImGui::TextWrapped("%s", note.c_str());
                    ImGui::PopStyleColor();
                }
            }
        }
    };
    draw_group(true, genes, !slots.empty());
    const bool genes_done = !done_key.empty();
    const std::string gene_key = done_key;
    done_key.clear();
    ImGui::Spacing();
    ImGui::Spacing();
    ImGui::PushFont(bold_font());
    ImGui::TextColored(kColourCaption, "Shared by all nine");
    ImGui::PopFont();
    ImGui::TextDisabled("and by the next reset");
    draw_group(false, fixed, true);
    ImGui::PopItemWidth();

    if (genes_done && !slots.empty()) {
        const auto fields = changed_fields(shown_effect.settings, genes, cls, true);
        if (!fields.empty()) {
            std::vector<fx::EffectSettings> values;
            std::string why;
            for (int slot : slots) {
                const fx::Effect& e = session.candidate(slot).effect.get();
                fx::EffectSettings v = with_fields(e.settings, genes, fields);
                if (const std::string n = make_valid(v, e.cls); !n.empty() && why.empty())
                    why = (slots.size() > 1 ? "Candidate " + std::to_string(slot + 1) + ": " : "") + n;
                values.push_back(v);
            }
            const std::string what = field_names(fields) + (all_nine ? " of all nine" : " of " + slot_list(slots));
            act.edit_candidates(slots, values, what, fields);
            if (!why.empty()) {
                note = why;
                note_key = gene_key;
                note_until = now + kNoteSeconds;
            }
        }
    }
    if (!done_key.empty()) {
        const auto fields = changed_fields(session.settings(), fixed, cls, false);
        if (!fields.empty()) {
            fx::EffectSettings v = with_fields(session.settings(), fixed, fields);
            if (const std::string n = make_valid(v, cls); !n.empty()) {
                note = n;
                note_key = done_key;
                note_until = now + kNoteSeconds;
            }
            act.set_settings(v, field_names(fields));
        }
    }
    if (!unpin_key.empty()) act.unpin(unpin_key);
    else if (clear_pins) act.clear_pins();
    if (!note.empty()) last_note = note;
    probe.value("settings_note", last_note);
}

void SettingsPanel::DrawEvolution(const iec::Session& session, Actions& act) {
    if (!ImGui::IsAnyItemActive()) evo_draft = session.evolution();
    iec::EvolutionSettings& e = evo_draft;
    bool commit = false;
    auto released = [&] { commit |= ImGui::IsItemDeactivatedAfterEdit(); };
    ImGui::PushItemWidth(-170.0f);

    heading("Offspring");
    commit |= ImGui::Checkbox("Keep the parent in slot 1", &e.keep_parent);
    tip("The candidate you picked stays, unchanged, in the first cell of the next generation, so a good one is never lost.");
    float strength = static_cast<float>(e.strength);
    const std::string words = std::string(change_words(e.strength)) + " (%.2f)";
    if (ImGui::SliderFloat("Offspring change", &strength, 0.0f, 4.0f, words.c_str(), ImGuiSliderFlags_AlwaysClamp)) e.strength = strength;
    released();
    tip("How different the nine offspring are from their parent: 0.5 a small change, 1 medium, 2 large; 0 copies it.\n"
        "The toolbar's Small / Medium / Large change buttons (keys 1, 2, 3) set it too.");
    commit |= ImGui::Checkbox("Fine-tune only", &e.refine);
    tip("Offspring only nudge the strengths of existing links, never grow new ones: for polishing an effect you almost like.");
    if (e.refine) {
        float p = static_cast<float>(e.refine_power);
        if (ImGui::SliderFloat("Fine-tune step", &p, 0.001f, 0.5f, "%.3f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) e.refine_power = p;
        released();
        tip("How far each link strength moves when fine-tuning.");
    }

    heading("How the network grows");
    auto prob = [&](const char* label, double& v, const char* help) {
        float f = static_cast<float>(v);
        if (ImGui::SliderFloat(label, &f, 0.0f, 1.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp)) v = f;
        released();
        tip(std::string(help) + "\nA chance per offspring, 0 never to 1 always.");
    };
    prob("Grow a new node", e.mutation.add_node_prob, "Splits a link with a new node: the effect can learn more complex motion and colour.");
    prob("Grow a new link", e.mutation.add_connection_prob, "Connects two nodes that were not connected: a new influence on motion or colour.");
    prob("Switch a link on or off", e.mutation.toggle_enable_prob, "Turns an existing link off (or back on): an influence disappears or returns.");
    prob("Change the function", e.mutation.activation_change_prob, "Gives the network another function (wavy, smooth, stepped...), which changes the look a lot.");
    heading("Link strengths");
    prob("Nudge link strengths", e.mutation.weight_mutate_prob, "Changes the strengths of the links a little: the effect stays close to its parent.");
    float power = static_cast<float>(e.mutation.weight_perturb_power);
    if (ImGui::SliderFloat("How far links are nudged", &power, 0.0f, 3.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp)) e.mutation.weight_perturb_power = power;
    released();
    tip("The size of each nudge: small values refine, large values surprise.");

    heading("Functions new candidates may use");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("For resets and when offspring change their function. With none ticked, the paper's seven are used.");
    ImGui::PopStyleColor();
    for (int i = 0; i < neat::kActivationCount; ++i) {
        const auto a = static_cast<neat::Activation>(i);
        if (a == neat::Activation::Sigmoid) continue;  // (0, 1) only: not a particle function
        auto& list = e.mutation.allowed_activations;
        bool on = std::find(list.begin(), list.end(), a) != list.end();
        const std::string name = spaced(neat::activation_name(a));
        if (i % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + 10.0f);
        if (ImGui::Checkbox(name.c_str(), &on)) {
            if (on) list.push_back(a);
            else list.erase(std::remove(list.begin(), list.end(), a), list.end());
            commit = true;
        }
        tip(std::string(activation_look(a)) + ": " + std::string(activation_help(a)));
    }
    ImGui::PopItemWidth();
    if (commit) act.set_evolution(e);
}

}  // namespace neatfx::app
