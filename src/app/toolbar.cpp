// The toolbar and its steering row (toolbar.h).
#include "app/toolbar.h"

#include <string>

#include <imgui.h>

#include "app/frame_rate.h"
#include "app/settings_panel.h"
#include "app/style.h"
#include "app/words.h"

namespace neatfx::app {

namespace {

/// Starts a new row when an item `width` pixels wide would pass the window's right edge, so a
/// narrow window (1280 pixels and less) still shows every button.
void wrap_for(float width) {
    if (ImGui::GetCursorPosX() + width > ImGui::GetWindowContentRegionMax().x) ImGui::NewLine();
}

bool button(const char* label, const char* tip, bool enabled = true) {
    wrap_for(ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x);
    ImGui::BeginDisabled(!enabled);
    const bool pressed = ImGui::Button(label);
    ImGui::EndDisabled();
    if (tip != nullptr && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
    ImGui::SameLine();
    return pressed;
}

void separator() {
    ImGui::TextDisabled("|");
    ImGui::SameLine();
}

}  // namespace

void Toolbar::Draw(const iec::Session& session, const View& view, Actions& act, Dialogs& dialogs, Probe& probe) {
    if (button("New generation (N)", "Nine variations of the candidate you clicked (several: they are crossed)",
               !session.selection().empty())) {
        act.new_generation(iec::Steer::AsSet);
    }
    if (button("Slider (L)", "Nine steps in between: from candidate 1 to the one you clicked, from the first of two "
                             "you clicked to the second, or a 3x3 plane of three you clicked. With none clicked, nine "
                             "steps from candidate 1 toward where your picks point. Pick the step you like best")) {
        act.slider();
    }
    probe.rect("toolbar/slider", last_item_rect());
    if (button("Reset (R)", "Nine brand-new random candidates of the class on screen (the arrow beside it, or the "
                            "Effect tab, resets in another class)")) {
        act.reset();
    }
    ImGui::SameLine(0.0f, 2.0f);
    if (ImGui::BeginCombo("##reset_class", nullptr, ImGuiComboFlags_NoPreview | ImGuiComboFlags_PopupAlignLeft)) {
        SettingsPanel::ClassChoices(act, probe, session.cls());
        ImGui::EndCombo();
    }
    probe.rect("fields/reset_class", last_item_rect());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Reset in another class: generic, beam, plane or trail");
    ImGui::SameLine();
    separator();
    if (button("Undo", "Ctrl+Z: back to the generation before", session.can_undo())) act.undo();
    if (button("Redo", "Ctrl+Y or Ctrl+Shift+Z", session.can_redo())) act.redo();
    separator();
    if (button("Save", "Ctrl+S: save the selected candidate as an effect file (.neatfx)", view.target_slot >= 0)) dialogs.RequestSave(session, view, act);
    if (button("Open", "Ctrl+O: open an effect file; it and eight variations become a new generation")) dialogs.RequestOpen(view);
    if (button("Export", "Ctrl+E: the selected candidate as a picture (PNG), an animation (GIF) or a sprite sheet, "
                         "made in the background", view.target_slot >= 0 && !view.export_job)) {
        dialogs.RequestExport(session, view, act);
    }
    if (button("Evolve toward...", "Search for nine effects close to a reference (the selected candidate, a star or an "
                                   "effect file) in the background; they come in as a new generation",
               !view.toward_job)) {
        dialogs.toward.Request(session, view, act);
    }
    probe.rect("toolbar/evolve_toward", last_item_rect());
    if (button("Publish...", "Ctrl+P: the selected candidate to a gallery server (neatfx serve), as a branch of the gallery "
                             "effect it descends from", view.target_slot >= 0))
        dialogs.publish.Request(session, view, act);
    probe.rect("toolbar/publish", last_item_rect());
    separator();
    if (button(view.paused ? "Play (Space)" : "Pause (Space)", "Stop or restart the animation of the nine")) act.set_paused(!view.paused);
    if (button("Step", "One frame forward while paused (.)", view.paused)) act.step_once();
    if (button("Restart", "Every candidate back to its first frame")) act.restart_all();
    ImGui::SetNextItemWidth(110.0f);
    float speed = view.playback_speed;
    if (ImGui::SliderFloat("##speed", &speed, 0.1f, 3.0f, "speed %.1fx", ImGuiSliderFlags_AlwaysClamp)) act.set_playback_speed(speed);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("How fast the animations play (the effects themselves do not change)");
    ImGui::SameLine();
    separator();
    const bool zoomed = view.mode == Mode::Zoom;
    if (button(zoomed ? "Grid (Esc)" : "Zoom (Z)", zoomed ? "Back to the nine" : "The selected candidate large, with its network")) {
        if (zoomed) act.unzoom();
        else act.zoom(view.target_slot < 0 ? 0 : view.target_slot);
    }
    if (button("View", "Floor grid, background, glow, one camera for all nine, the graphics card")) ImGui::OpenPopup("##view");
    probe.rect("toolbar/view", last_item_rect());
    DrawViewMenu(view, act, probe);
    if (button("?", "Every key (F1)")) act.set_help(!view.show_help);
    ImGui::NewLine();
    DrawSteering(session, act);
    ImGui::NewLine();
    ImGui::Separator();
}

void Toolbar::DrawSteering(const iec::Session& session, Actions& act) {
    const iec::EvolutionSettings& e = session.evolution();
    const bool picked = !session.selection().empty();
    ImGui::AlignTextToFramePadding();
    ImGui::TextDisabled("Offspring:");
    ImGui::SameLine();
    struct Step {
        const char* label;
        double strength;
        const char* tip;
    };
    static constexpr Step kSteps[] = {
        {"Small change", kSmallChange, "Offspring stay close to what you picked (keys 1, 2, 3 pick the size)"},
        {"Medium change", kMediumChange, "Offspring differ clearly but keep its character (the default)"},
        {"Large change", kLargeChange, "Offspring move far from what you picked"},
    };
    const std::string_view now = change_words(e.strength);
    for (int i = 0; i < 3; ++i) {
        const Step& st = kSteps[i];
        const bool on = change_words(st.strength) == now;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        const std::string label = std::string(st.label) + " (" + std::to_string(i + 1) + ")";
        const bool pressed = button(label.c_str(), st.tip);
        if (on) ImGui::PopStyleColor();
        if (pressed) act.set_change(st.strength);
    }
    bool refine = e.refine;
    if (ImGui::Checkbox("Fine-tune (T)", &refine)) act.set_refine(refine);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Small steps that are still visibly different: only the link strengths move, nothing new grows. For polishing an effect you almost like.");
    ImGui::SameLine();
    separator();
    if (button("More like this (M)", "Nine close variations of what you picked: explore near it", picked))
        act.new_generation(iec::Steer::MoreLikeThis);
    if (button("Surprise me (Shift+N)", "Nine bold variations of what you picked: jump far from it", picked))
        act.new_generation(iec::Steer::SurpriseMe);
}

void Toolbar::DrawViewMenu(const View& view, Actions& act, Probe& probe) {
    if (!ImGui::BeginPopup("##view")) return;
    Preferences p = *view.prefs;
    ImGui::TextDisabled("How the candidates are shown (not saved in effects)");
    ImGui::Checkbox("Floor grid", &p.ground_grid);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Lines on the ground under every effect, so you can see which way is up");
    ImGui::SetNextItemWidth(160.0f);
    ImGui::SliderFloat("Floor line spacing", &p.grid_spacing, 0.0f, 5.0f, p.grid_spacing <= 0.0f ? "fitted" : "%.2f units", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Units between floor lines; all the way left fits them to each effect's size");
    ImGui::ColorEdit3("Background", &p.background.x, ImGuiColorEditFlags_NoInputs);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The colour behind the effects (exports use it too)");
    ImGui::SetNextItemWidth(160.0f);
    ImGui::SliderFloat("Glow", &p.glow, 0.2f, 4.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("How bright the particles shine in the editor");
    ImGui::Checkbox("Trails as ribbons", &p.trail_ribbon);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Trail effects drawn as connected ribbons; off: as the paper's stream of dots");
    ImGui::Checkbox("One camera for all nine", &p.shared_camera);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Frame all nine from the same viewpoint and distance, so their sizes compare; off: each is framed to fill its cell");
    ImGui::Checkbox("Simulate on the graphics card", &p.gpu_simulation);
    probe.rect("view/gpu_simulation", last_item_rect());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Generic effects run on the graphics card and are drawn from it, for a million particles and more; other classes stay on the processor");
    bool adaptive = view.adaptive_quality;
    if (ImGui::Checkbox("Keep the animation smooth", &adaptive)) act.set_adaptive_quality(adaptive);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("When frames get slow (a computer without a graphics card), draw the glow more simply to keep 30 frames a second");
    ImGui::TextDisabled("Drawing: %s, %.0f frames a second", quality_name(view.quality_level), view.fps);
    ImGui::EndPopup();
    if (!(p == *view.prefs)) act.set_preferences(p);
}

}  // namespace neatfx::app
