/// The toolbar, its dialogs and the help overlay (toolbar.h).
#include "app/toolbar.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <imgui.h>

#include "app/app.h"
#include "app/style.h"
#include "app/words.h"
#include "export/export.h"
#include "render/gif.h"

namespace neatfx::app {

namespace {

bool button(const char* label, const char* tip, bool enabled = true) {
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

std::string candidate_file_name(const App& app, int slot, const char* ext) {
    const auto& f = app.session.candidate(slot);
    std::string base = f.metadata.name.empty() ? "effect-" + (f.lineage.id.empty() ? std::to_string(slot + 1) : f.lineage.id)
                                               : f.metadata.name;
    for (char& c : base) {
        if (c == '/' || c == '\\' || c == ' ') c = '_';
    }
    return (app.effects_folder() / (base + ext)).string();
}

/// Enter in a path field, or the button: true when the dialog should act.
bool path_field(const char* label, char* buf, size_t size, bool& pending) {
    ImGui::SetNextItemWidth(520.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    // The proposed path is selected, so typing a name replaces it (a name alone goes into the folder).
    const bool enter = ImGui::InputText(label, buf, size, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (ImGui::IsItemActive()) pending = false;  // it has the keyboard: held typing goes to it
    return enter;
}


/// Whether `go` may write `full`: a new file, or one the designer asked to replace a second time
/// (`asked` remembers the first time). Says so under the path field while it exists.
bool may_write(bool go, const std::filesystem::path& full, std::string& asked) {
    std::error_code ec;
    const bool exists = !full.empty() && std::filesystem::exists(full, ec);
    if (!exists) asked.clear();
    if (exists) {
        ImGui::TextColored(kColourError, asked == full.string() ? "%s exists: Replace (or Enter) overwrites it"
                                                                : "%s exists: you will be asked before it is replaced",
                           full.filename().string().c_str());
    }
    if (go && exists && asked != full.string()) {
        asked = full.string();
        return false;
    }
    if (go) asked.clear();
    return go;
}

/// Simulated seconds before the first exported frame (as the CLI's --warmup default).
constexpr double kExportWarmup = 3.0;

/// The dialog's choices as an export request. The extension wins: a path ending in .gif is a
/// GIF, anything else a PNG (the flipbook's sheet is a PNG too).
exports::Request export_request(const Toolbar& t, const App& app) {
    exports::Request r;
    const std::string ext = std::filesystem::path(t.export_path).extension().string();
    r.kind = ext == ".gif" || ext == ".GIF" ? exports::Kind::Gif
             : t.export_kind == 2           ? exports::Kind::Flipbook
                                            : exports::Kind::Png;
    r.output = t.export_path;
    r.frame.width = r.frame.height = std::clamp(t.export_size, 16, 4096);
    r.frame.background = app.prefs.background;
    r.cell = std::clamp(t.export_size, 16, 512);
    r.frames = std::clamp(t.export_frames, 1, 1000);
    if (r.kind == exports::Kind::Gif) r.fps = std::clamp(double(t.export_fps), 1.0, render::kMaxGifFps);
    r.warmup = kExportWarmup;
    return r;
}

}  // namespace

void Toolbar::RequestSave(App& app) {
    const int slot = app.target_slot();
    if (slot < 0) return app.error("select a candidate to save (click it), or zoom into one");
    std::snprintf(save_path, sizeof save_path, "%s", candidate_file_name(app, slot, ".neatfx").c_str());
    open_save = text_pending = true;
    replace_asked.clear();
}

void Toolbar::RequestOpen(App& app) {
    if (open_path[0] == '\0') std::snprintf(open_path, sizeof open_path, "%s/", app.effects_folder().string().c_str());
    open_open = text_pending = true;
}

void Toolbar::RequestExport(App& app) {
    if (app.export_job) return app.error("an export is running: wait for it or cancel it (status bar)");
    const int slot = app.target_slot();
    if (slot < 0) return app.error("select a candidate to export (click it), or zoom into one");
    const char* ext = export_kind == 0 ? ".png" : export_kind == 1 ? ".gif" : "-flipbook.png";
    std::snprintf(export_path, sizeof export_path, "%s", candidate_file_name(app, slot, ext).c_str());
    open_export = text_pending = true;
    replace_asked.clear();
}

void Toolbar::Draw(App& app) {
    if (button("New generation (N)", "Nine variations of the candidate you clicked (several: they are crossed)",
               !app.session.selection().empty())) {
        app.new_generation();
    }
    if (button("Reset (R)", "Nine brand-new random candidates of the class on screen (the arrow beside it, or the "
                            "Effect tab, resets in another class)")) {
        app.reset();
    }
    ImGui::SameLine(0.0f, 2.0f);
    if (ImGui::BeginCombo("##reset_class", nullptr, ImGuiComboFlags_NoPreview | ImGuiComboFlags_PopupAlignLeft)) {
        SettingsPanel::ClassChoices(app, app.session.cls());
        ImGui::EndCombo();
    }
    app.field_rects["reset_class"] = last_item_rect();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Reset in another class: generic, beam, plane or trail");
    ImGui::SameLine();
    separator();
    if (button("Undo", "Ctrl+Z: back to the generation before", app.session.can_undo())) app.undo();
    if (button("Redo", "Ctrl+Y or Ctrl+Shift+Z", app.session.can_redo())) app.redo();
    separator();
    if (button("Save", "Ctrl+S: save the selected candidate as an effect file (.neatfx)", app.target_slot() >= 0)) RequestSave(app);
    if (button("Open", "Ctrl+O: open an effect file; it and eight variations become a new generation")) RequestOpen(app);
    if (button("Export", "Ctrl+E: the selected candidate as a picture (PNG), an animation (GIF) or a sprite sheet, "
                         "made in the background", app.target_slot() >= 0 && !app.export_job)) {
        RequestExport(app);
    }
    separator();
    if (button(app.paused ? "Play (Space)" : "Pause (Space)", "Stop or restart the animation of the nine")) app.paused = !app.paused;
    if (button("Step", "One frame forward while paused (.)", app.paused)) app.step_once = true;
    if (button("Restart", "Every candidate back to its first frame")) app.restart_all();
    ImGui::SetNextItemWidth(110.0f);
    ImGui::SliderFloat("##speed", &app.playback_speed, 0.1f, 3.0f, "speed %.1fx", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("How fast the animations play (the effects themselves do not change)");
    ImGui::SameLine();
    separator();
    const bool zoomed = app.mode == Mode::Zoom;
    if (button(zoomed ? "Grid (Esc)" : "Zoom (Z)", zoomed ? "Back to the nine" : "The selected candidate large, with its network")) {
        if (zoomed) app.unzoom();
        else app.zoom(app.target_slot() < 0 ? 0 : app.target_slot());
    }
    if (button("View", "Floor grid, background, glow, one camera for all nine")) ImGui::OpenPopup("##view");
    DrawViewMenu(app);
    if (button("?", "Every key (F1)")) app.show_help = !app.show_help;
    ImGui::NewLine();
    DrawSteering(app);
    ImGui::NewLine();
    ImGui::Separator();
}

void Toolbar::DrawSteering(App& app) {
    const iec::EvolutionSettings& e = app.session.evolution();
    const bool picked = !app.session.selection().empty();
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
        if (pressed) app.set_change(st.strength);
    }
    bool refine = e.refine;
    if (ImGui::Checkbox("Fine-tune (T)", &refine)) app.set_refine(refine);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Small steps that are still visibly different: only the link strengths move, nothing new grows. For polishing an effect you almost like.");
    ImGui::SameLine();
    separator();
    if (button("More like this (M)", "Nine close variations of what you picked: explore near it", picked))
        app.new_generation(iec::Steer::MoreLikeThis);
    if (button("Surprise me (Shift+N)", "Nine bold variations of what you picked: jump far from it", picked))
        app.new_generation(iec::Steer::SurpriseMe);
}

void Toolbar::DrawViewMenu(App& app) {
    if (!ImGui::BeginPopup("##view")) return;
    Preferences& p = app.prefs;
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
    ImGui::Checkbox("One camera for all nine", &p.shared_camera);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Frame all nine from the same viewpoint and distance, so their sizes compare; off: each is framed to fill its cell");
    ImGui::Checkbox("Keep the animation smooth", &app.frame_rate.adaptive);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("When frames get slow (a computer without a graphics card), draw the glow more simply to keep 30 frames a second");
    ImGui::TextDisabled("Drawing: %s, %.0f frames a second", quality_name(app.frame_rate.level()), app.fps);
    ImGui::EndPopup();
}

void Toolbar::DrawDialogs(App& app) {
    if (open_save) ImGui::OpenPopup("Save effect");
    if (open_open) ImGui::OpenPopup("Open effect");
    if (open_export) ImGui::OpenPopup("Export");
    const bool requested = open_save || open_open || open_export;
    open_save = open_open = open_export = false;
    if (!requested && !ImGui::IsPopupOpen("Save effect") && !ImGui::IsPopupOpen("Open effect") && !ImGui::IsPopupOpen("Export"))
        text_pending = false;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

    if (ImGui::BeginPopupModal("Save effect", nullptr, flags)) {
        ImGui::Text("Candidate %d to a .neatfx effect file (the folder is created):", app.target_slot() + 1);
        ImGui::TextDisabled("A name without a folder goes into %s", app.effects_folder().string().c_str());
        bool go = path_field("Path", save_path, sizeof save_path, text_pending);
        ImGui::SetNextItemWidth(520.0f);
        ImGui::InputTextWithHint("Name", "stored in the file's metadata", save_name, sizeof save_name);
        const std::filesystem::path full = effect_file_path(save_path, app.effects_folder());
        ImGui::TextDisabled("%s", full.string().c_str());
        go |= ImGui::Button(replace_asked == full.string() ? "Replace" : "Save");
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        go = may_write(go, full, replace_asked);
        if (go) {
            app.save_effect(save_path, save_name);
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopupModal("Open effect", nullptr, flags)) {
        ImGui::TextUnformatted("A .neatfx file seeds a new generation: it in slot 1 and eight mutants.");
        bool go = path_field("Path", open_path, sizeof open_path, text_pending);
        go |= ImGui::Button("Open");
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        if (go) {
            app.open_effect(open_path);
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    app.export_dialog.open = false;
    if (ImGui::BeginPopupModal("Export", nullptr, flags)) {
        app.export_dialog.open = true;
        const int slot = app.target_slot();
        ImGui::Text("Candidate %d, rendered offscreen:", slot + 1);
        const int before = export_kind;
        ImGui::RadioButton("PNG", &export_kind, 0);
        ImGui::SameLine();
        ImGui::RadioButton("GIF", &export_kind, 1);
        app.export_dialog.gif = last_item_rect();
        ImGui::SameLine();
        ImGui::RadioButton("Flipbook (8x8 sprite sheet + .json)", &export_kind, 2);
        if (export_kind != before && slot >= 0) {
            const char* ext = export_kind == 0 ? ".png" : export_kind == 1 ? ".gif" : "-flipbook.png";
            std::snprintf(export_path, sizeof export_path, "%s", candidate_file_name(app, slot, ext).c_str());
        }
        bool go = path_field("Path", export_path, sizeof export_path, text_pending);
        ImGui::SetNextItemWidth(160.0f);
        ImGui::SliderInt(export_kind == 2 ? "Cell size" : "Size", &export_size, 64, export_kind == 2 ? 256 : 1024, "%d", ImGuiSliderFlags_AlwaysClamp);
        if (export_kind == 1) {
            ImGui::SetNextItemWidth(160.0f);
            ImGui::SliderInt("Frames", &export_frames, 2, 240, "%d", ImGuiSliderFlags_AlwaysClamp);
            ImGui::SetNextItemWidth(160.0f);
            ImGui::SliderFloat("Fps", &export_fps, 5.0f, 50.0f, "%.0f", ImGuiSliderFlags_AlwaysClamp);
        }
        const std::filesystem::path full = full_path(export_path, app.effects_folder());
        ImGui::TextDisabled("%s", full.string().c_str());
        go |= ImGui::Button(replace_asked == full.string() ? "Replace" : "Export");
        app.export_dialog.go = last_item_rect();
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        go = may_write(go, full, replace_asked);
        app.export_dialog.replace = replace_asked == full.string();
        if (go && slot >= 0) {
            app.start_export(slot, export_request(*this, app));
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

void Toolbar::DrawExportProgress(App& app) {
    const exports::BackgroundExport& job = *app.export_job;
    const exports::Status st = job.status();
    const exports::Kind kind = job.request().kind;
    ImGui::TextColored(kColourInfo, "Exporting %s to %s", exports::kind_name(kind),
                       job.request().output.filename().string().c_str());
    ImGui::SameLine();
    // The bar fills once per phase; its text names the phase and counts in it ("rendering frame
    // 22 / 48", then "encoding frame 3 / 48"), so the numbers are what a person expects.
    const std::string text = job.cancelling() ? std::string("cancelling...")
                             : st.total > 0   ? exports::progress_text(kind, st.phase, st.done, st.total)
                                              : std::string("starting...");
    const float fraction = st.total > 0 ? float(st.done) / float(st.total) : 0.0f;
    ImGui::ProgressBar(fraction, ImVec2(std::clamp(ImGui::GetContentRegionAvail().x * 0.4f, 160.0f, 420.0f), 0), text.c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(job.cancelling());
    if (ImGui::Button("Cancel##export")) app.cancel_export();
    ImGui::EndDisabled();
    app.export_cancel_rect = last_item_rect();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("stop the export; nothing is written");
}

void HelpOverlay::Draw(App& app) {
    if (!app.show_help) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(vp->WorkSize.x - 40.0f, vp->WorkSize.y - 40.0f));
    ImGui::SetNextWindowBgAlpha(0.96f);
    if (!ImGui::Begin("Keys and mouse", &app.show_help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                                          ImGuiWindowFlags_NoCollapse)) {
        ImGui::End();
        return;
    }
    static const char* const rows[][2] = {
        {"click", "pick the candidate you like"},
        {"Ctrl-click or Shift-click", "pick several (or drop one): their offspring are crossed"},
        {"N", "new generation: nine variations of what you picked"},
        {"M", "more like this: nine close variations of what you picked"},
        {"Shift+N", "surprise me: nine bold variations of what you picked"},
        {"1, 2, 3", "offspring make a small, medium or large change"},
        {"T", "fine-tune on or off: small steps that still differ"},
        {"R", "reset: nine brand-new random candidates"},
        {"double-click, Z or Enter", "zoom into the picked candidate (its network beside it)"},
        {"Esc", "back to the nine; closes this help"},
        {"F, or the star in a cell", "mark the picked candidate as a favourite (Stars tab)"},
        {"Ctrl+Z", "undo: back to the generation before"},
        {"Ctrl+Y or Ctrl+Shift+Z", "redo"},
        {"Ctrl+S", "save the picked candidate as an effect file"},
        {"Ctrl+O", "open an effect file as the seed of a new generation"},
        {"Ctrl+E", "export the picked candidate: PNG, GIF or sprite sheet"},
        {"Space", "pause or play the animation"},
        {". (full stop)", "one frame forward while paused"},
        {"zoom view: drag / wheel", "turn the camera / move it closer or further"},
        {"zoom view: double-click", "back to the starting view"},
        {"a number: drag", "change it; one drag is one undo step"},
        {"a number: click or double-click", "type a new value; Enter applies it, Esc cancels"},
        {"History tab", "click a generation to go back to it"},
        {"Stars tab", "your favourites: name them, show them again"},
        {"a file name", "a name alone goes into the folder last used; an existing file is replaced only when you confirm"},
        {"F1 or ?", "this help"},
    };
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("does", ImGuiTableColumnFlags_WidthFixed, 430.0f);
        for (const auto& r : rows) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(kColourAccent, "%s", r[0]);
            ImGui::TableNextColumn();
            ImGui::TextWrapped("%s", r[1]);
        }
        ImGui::EndTable();
    }
    ImGui::Spacing();
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 640.0f);
    ImGui::TextDisabled("While you type in a field, keys type; no shortcut fires. Everything is saved after every action in %s.",
                        app.session_path.string().c_str());
    ImGui::PopTextWrapPos();
    const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
    app.help_rect = {wp.x, wp.y, ws.x, ws.y};
    ImGui::End();
}

}  // namespace neatfx::app
