/// The settings panel: session effect settings, evolution settings, view (settings_panel.h).
#include "app/settings_panel.h"

#include <algorithm>
#include <cstring>
#include <string>

#include <imgui.h>

#include "app/app.h"
#include "app/style.h"
#include "fx/settings_schema.h"
#include "neat/activation.h"

namespace neatfx::app {

namespace {

/// Collects "was this item released after an edit" over a panel: one drag = one commit.
struct Commit {
    bool now = false;
    void item() { now |= ImGui::IsItemDeactivatedAfterEdit(); }
    void changed(bool c) { now |= c; }
};

void heading(const char* text) {
    ImGui::Spacing();
    ImGui::PushFont(bold_font());
    ImGui::TextColored(kColourAccent, "%s", text);
    ImGui::PopFont();
    ImGui::Separator();
}

template <class E, class NameFn>
bool enum_combo(const char* label, E& value, int count, NameFn name) {
    bool changed = false;
    const std::string current(name(value));
    if (ImGui::BeginCombo(label, current.c_str())) {
        for (int i = 0; i < count; ++i) {
            const E e = static_cast<E>(i);
            const std::string n(name(e));
            if (ImGui::Selectable(n.c_str(), e == value)) {
                value = e;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

/// The field's tooltip: its sentence, unit and range, from the schema.
void field_tooltip(const fx::SettingField& f) {
    if (!ImGui::IsItemHovered()) return;
    std::string tip(f.tooltip);
    if (f.type == fx::FieldType::Count || f.type == fx::FieldType::Number) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "\n%g to %g%s%s", f.lo, f.hi, f.unit.empty() ? "" : " ",
                      std::string(f.unit).c_str());
        tip += buf;
    }
    ImGui::SetTooltip("%s", tip.c_str());
}

/// One schema field as its widget; true when an edit is complete (released, picked or toggled).
bool field_widget(const fx::SettingField& f, fx::EffectSettings& s) {
    const std::string label(f.label);
    bool done = false;
    switch (f.type) {
        case fx::FieldType::Count: {
            int v = static_cast<int>(std::min<uint32_t>(s.*f.count, 2000000000u));
            ImGui::DragInt(label.c_str(), &v, static_cast<float>(f.ui_step), static_cast<int>(f.lo),
                           static_cast<int>(std::min(f.hi, 2e9)), "%d", ImGuiSliderFlags_AlwaysClamp);
            s.*f.count = static_cast<uint32_t>(std::max(v, 0));
            done = ImGui::IsItemDeactivatedAfterEdit();
            break;
        }
        case fx::FieldType::Number: {
            float v = static_cast<float>(fx::field_value(s, f));
            const std::string format(f.format.empty() ? "%.3f" : f.format);
            if (ImGui::DragFloat(label.c_str(), &v, static_cast<float>(f.ui_step), static_cast<float>(f.lo),
                                 static_cast<float>(f.hi), format.c_str(), ImGuiSliderFlags_AlwaysClamp))
                fx::set_field_value(s, f, v);
            done = ImGui::IsItemDeactivatedAfterEdit();
            break;
        }
        case fx::FieldType::Flag: done = ImGui::Checkbox(label.c_str(), &(s.*f.flag)); break;
        case fx::FieldType::Choice: {
            const int current = f.get_choice(s);
            if (ImGui::BeginCombo(label.c_str(), std::string(f.choices[static_cast<size_t>(current)]).c_str())) {
                for (size_t i = 0; i < f.choices.size(); ++i) {
                    if (ImGui::Selectable(std::string(f.choices[i]).c_str(), static_cast<int>(i) == current)) {
                        f.set_choice(s, static_cast<int>(i));
                        done = true;
                    }
                }
                ImGui::EndCombo();
            }
            break;
        }
        case fx::FieldType::Text: {
            char buf[512];
            std::snprintf(buf, sizeof buf, "%s", (s.*f.text).c_str());
            if (ImGui::InputTextWithHint(label.c_str(), "built-in glow", buf, sizeof buf)) s.*f.text = buf;
            done = ImGui::IsItemDeactivatedAfterEdit();
            break;
        }
    }
    field_tooltip(f);
    return done;
}

}  // namespace

void SettingsPanel::Draw(App& app) {
    // The draft follows the session except while this panel is being edited.
    if (!ImGui::IsAnyItemActive()) draft = app.session.settings();
    Commit commit;
    fx::EffectSettings& s = draft;
    ImGui::PushItemWidth(-120.0f);

    heading("Class");
    fx::EffectClass cls = app.session.cls();
    if (enum_combo("Class", cls, fx::kEffectClassCount, fx::class_name)) {
        app.report(app.session.set_class(cls), std::string("Class for the next reset: ") + std::string(fx::class_name(cls)));
    }
    if (ImGui::SmallButton("Reset now")) app.reset();
    ImGui::SameLine();
    ImGui::TextDisabled("(a reset uses the class)");

    // Every field the shown candidates' class or the reset class uses, from the schema table,
    // with the view options (not part of effects) after the look.
    const fx::EffectClass shown = app.session.candidate(0).effect->cls;
    for (int g = 0; g < fx::kGroupCount; ++g) {
        const auto group = static_cast<fx::Group>(g);
        bool headed = false;
        for (const fx::SettingField& f : fx::settings_schema()) {
            if (f.group != group || !(f.applies_to(shown) || f.applies_to(cls))) continue;
            if (!headed) heading(std::string(fx::group_name(group)).c_str());
            headed = true;
            ImGui::PushID(f.key.data(), f.key.data() + f.key.size());
            commit.changed(field_widget(f, s));
            ImGui::PopID();
        }
        if (group == fx::Group::Look) {
            heading("View (not saved in effects)");
            ImGui::ColorEdit3("Background", &app.background.x, ImGuiColorEditFlags_NoInputs);
            ImGui::SameLine();
            ImGui::Checkbox("Ground grid", &app.style.ground_grid);
            ImGui::SliderFloat("Glow", &app.style.intensity, 0.2f, 4.0f, "%.2f");
        }
    }
    if (const std::string problem = fx::validate_settings(s); !problem.empty())
        ImGui::TextColored(kColourError, "%s (it will be corrected when applied)", problem.c_str());
    ImGui::PopItemWidth();
    if (commit.now) {
        app.report(app.session.set_settings(fx::clamp_settings(s, app.session.cls())), "Settings applied to the nine");
    }
}

void SettingsPanel::DrawEvolution(App& app) {
    if (!ImGui::IsAnyItemActive()) evo_draft = app.session.evolution();
    iec::EvolutionSettings& e = evo_draft;
    Commit commit;
    ImGui::PushItemWidth(-150.0f);

    heading("Offspring");
    commit.changed(ImGui::Checkbox("Keep the parent (slot 1)", &e.keep_parent));
    float strength = static_cast<float>(e.strength);
    if (ImGui::SliderFloat("Mutation strength", &strength, 0.0f, 4.0f, "%.2f")) e.strength = strength;
    commit.item();
    commit.changed(ImGui::Checkbox("Refine mode", &e.refine));
    ImGui::SameLine();
    ImGui::TextDisabled("weights only, small steps");
    if (e.refine) {
        float p = static_cast<float>(e.refine_power);
        if (ImGui::SliderFloat("Refine step", &p, 0.001f, 0.5f, "%.3f", ImGuiSliderFlags_Logarithmic)) e.refine_power = p;
        commit.item();
    }

    heading("Structural mutation");
    auto prob = [&](const char* label, double& v) {
        float f = static_cast<float>(v);
        if (ImGui::SliderFloat(label, &f, 0.0f, 1.0f, "%.3f")) v = f;
        commit.item();
    };
    prob("Add node", e.mutation.add_node_prob);
    prob("Add connection", e.mutation.add_connection_prob);
    prob("Toggle connection", e.mutation.toggle_enable_prob);
    prob("New activation", e.mutation.activation_change_prob);
    heading("Weights");
    prob("Mutate weights", e.mutation.weight_mutate_prob);
    float power = static_cast<float>(e.mutation.weight_perturb_power);
    if (ImGui::SliderFloat("Perturbation", &power, 0.0f, 3.0f, "%.2f")) e.mutation.weight_perturb_power = power;
    commit.item();

    heading("Allowed activations");
    ImGui::TextDisabled("for resets and activation mutations (none = Table I)");
    for (int i = 0; i < neat::kActivationCount; ++i) {
        const auto a = static_cast<neat::Activation>(i);
        if (a == neat::Activation::Sigmoid) continue;  // (0, 1) only: not a particle function
        auto& list = e.mutation.allowed_activations;
        bool on = std::find(list.begin(), list.end(), a) != list.end();
        const std::string name(neat::activation_name(a));
        if (i % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + 10.0f);
        if (ImGui::Checkbox(name.c_str(), &on)) {
            if (on) list.push_back(a);
            else list.erase(std::remove(list.begin(), list.end(), a), list.end());
            commit.changed(true);
        }
    }
    ImGui::PopItemWidth();
    if (commit.now) app.report(app.session.set_evolution(e));
}

}  // namespace neatfx::app
