/// The settings panel: session effect settings, evolution settings, view (settings_panel.h).
#include "app/settings_panel.h"

#include <algorithm>
#include <cstring>
#include <string>

#include <imgui.h>

#include "app/app.h"
#include "app/style.h"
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

bool drag_u32(const char* label, uint32_t& v, float speed, int lo, int hi) {
    int i = static_cast<int>(std::min<uint32_t>(v, 2000000000u));
    const bool c = ImGui::DragInt(label, &i, speed, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
    v = static_cast<uint32_t>(std::clamp(i, lo, hi));
    return c;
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

    heading("Emission");
    drag_u32("Max particles", s.max_particles, 20.0f, 1, 100000);
    commit.item();
    ImGui::DragFloat("Emission /s", &s.emission_rate, 5.0f, 0.0f, 100000.0f, "%.0f", ImGuiSliderFlags_AlwaysClamp);
    commit.item();
    ImGui::DragFloatRange2("Time to live", &s.ttl_min, &s.ttl_max, 0.05f, 0.01f, 60.0f, "%.2f s", "%.2f s",
                           ImGuiSliderFlags_AlwaysClamp);
    commit.item();
    commit.changed(enum_combo("Shape", s.shape, fx::kShapeCount, fx::shape_name));
    ImGui::DragFloat3("Shape size", &s.shape_size.x, 0.01f, 0.0f, 50.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    commit.item();

    heading("Motion");
    ImGui::DragFloat("Speed S", &s.speed_scale, 0.01f, 0.0f, 20.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    commit.item();
    ImGui::DragFloat("Max speed", &s.max_speed, 0.02f, 0.0f, 100.0f, "%.2f u/s", ImGuiSliderFlags_AlwaysClamp);
    commit.item();

    heading("Look");
    ImGui::DragFloat("Particle size", &s.particle_size, 0.002f, 0.0f, 5.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    commit.item();
    commit.changed(enum_combo("Blend", s.blend, fx::kBlendModeCount, fx::blend_name));
    char tex[512];
    std::snprintf(tex, sizeof tex, "%s", s.texture.c_str());
    if (ImGui::InputTextWithHint("Texture", "built-in glow", tex, sizeof tex)) s.texture = tex;
    commit.item();
    heading("View (not saved in effects)");
    ImGui::ColorEdit3("Background", &app.background.x, ImGuiColorEditFlags_NoInputs);
    ImGui::SameLine();
    ImGui::Checkbox("Ground grid", &app.style.ground_grid);
    ImGui::SliderFloat("Glow", &app.style.intensity, 0.2f, 4.0f, "%.2f");

    const fx::EffectClass shown = app.session.candidate(0).effect.cls;
    if (shown == fx::EffectClass::Beam || cls == fx::EffectClass::Beam) {
        heading("Beam");
        ImGui::DragFloat3("Target", &s.beam_target.x, 0.05f, -100.0f, 100.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        commit.item();
        drag_u32("Beams", s.beams_per_system, 0.1f, 1, 64);
        commit.item();
        drag_u32("Control points", s.control_points, 0.1f, 2, 32);
        commit.item();
        commit.changed(ImGui::Checkbox("Pin ends", &s.beam_pin_ends));
    }
    if (shown == fx::EffectClass::Plane || cls == fx::EffectClass::Plane) {
        heading("Plane");
        ImGui::DragFloat("Quad size", &s.quad_size, 0.01f, 0.001f, 10.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        commit.item();
        ImGui::DragFloat("Rise speed", &s.rise_speed, 0.01f, -20.0f, 20.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        commit.item();
    }
    if (shown == fx::EffectClass::Trail || cls == fx::EffectClass::Trail) {
        heading("Trail");
        drag_u32("Trail length", s.trail_length, 0.2f, 1, 256);
        commit.item();
        ImGui::DragFloat("Drop interval", &s.trail_interval, 0.002f, 0.001f, 1.0f, "%.3f s", ImGuiSliderFlags_AlwaysClamp);
        commit.item();
        ImGui::DragFloat("Trail size", &s.trail_size, 0.01f, 0.0f, 4.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        commit.item();
    }
    ImGui::PopItemWidth();
    if (commit.now) {
        app.report(app.session.set_settings(fx::clamp_settings(s)), "Settings applied to the nine");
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
