// The Save, Open and Export dialogs and the status bar's export progress (dialogs.h).
#include "app/dialogs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <imgui.h>

#include "app/style.h"
#include "export/export.h"

namespace neatfx::app {

namespace {

/// The candidate's name (or lineage id) as a file name in `folder` (none: the name alone).
std::string candidate_file_name(const iec::Session& session, const std::filesystem::path& folder, int slot, const char* ext) {
    const auto& f = session.candidate(slot);
    std::string base = f.metadata.name.empty() ? "effect-" + (f.lineage.id.empty() ? std::to_string(slot + 1) : f.lineage.id)
                                               : f.metadata.name;
    for (char& c : base) {
        if (c == '/' || c == '\\' || c == ' ') c = '_';
    }
    return (folder / (base + ext)).string();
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

/// The dialog's choices as an export request to `full` (the typed path made whole); the sliders
/// clamp what is typed into them, and exports::check_request judges the whole request. The extension wins: a path ending in .gif is a
/// GIF, anything else a PNG (the flipbook's sheet is a PNG too).
exports::Request export_request(const Dialogs& t, const View& view, const std::filesystem::path& full) {
    exports::Request r;
    const std::string ext = full.extension().string();
    r.kind = ext == ".gif" || ext == ".GIF" ? exports::Kind::Gif
             : t.export_kind == 2           ? exports::Kind::Flipbook
                                            : exports::Kind::Png;
    r.output = full;
    r.frame.width = r.frame.height = t.export_size;
    r.frame.background = view.prefs->background;
    r.flipbook.cell = t.export_size;
    r.frames = t.export_frames;
    if (r.kind == exports::Kind::Gif) r.flipbook.fps = double(t.export_fps);
    r.flipbook.warmup = kExportWarmup;
    return r;
}

}  // namespace

void Dialogs::RequestSave(const iec::Session& session, const View& view, Actions& act) {
    const int slot = view.target_slot;
    if (slot < 0) return act.error("select a candidate to save (click it), or zoom into one");
    std::snprintf(save_path, sizeof save_path, "%s", candidate_file_name(session, {}, slot, ".neatfx").c_str());
    open_save = text_pending = true;
    replace_asked.clear();
}

void Dialogs::RequestOpen(const View& view) {
    if (open_path[0] == '\0') std::snprintf(open_path, sizeof open_path, "%s/", view.effects_folder.string().c_str());
    if (open_browser.folder.empty()) open_browser.folder = view.effects_folder;
    open_open = text_pending = true;
}

void Dialogs::RequestExport(const iec::Session& session, const View& view, Actions& act) {
    if (view.export_job) return act.error("an export is running: wait for it or cancel it (status bar)");
    const int slot = view.target_slot;
    if (slot < 0) return act.error("select a candidate to export (click it), or zoom into one");
    const char* ext = export_kind == 0 ? ".png" : export_kind == 1 ? ".gif" : "-flipbook.png";
    std::snprintf(export_path, sizeof export_path, "%s", candidate_file_name(session, view.effects_folder, slot, ext).c_str());
    open_export = text_pending = true;
    replace_asked.clear();
}

void Dialogs::Draw(const iec::Session& session, const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe) {
    if (open_save) ImGui::OpenPopup("Save effect");
    if (open_open) ImGui::OpenPopup("Open effect");
    if (open_export) ImGui::OpenPopup("Export");
    const bool requested = open_save || open_open || open_export;
    open_save = open_open = open_export = false;
    if (!requested && !ImGui::IsPopupOpen("Save effect") && !ImGui::IsPopupOpen("Open effect") && !ImGui::IsPopupOpen("Export"))
        text_pending = false;
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

    if (ImGui::BeginPopupModal("Save effect", nullptr, flags)) {
        ImGui::Text("Candidate %d to a .neatfx effect file (the folder is created):", view.target_slot + 1);
        bool go = path_field("File", save_path, sizeof save_path, text_pending);
        ImGui::SetNextItemWidth(520.0f);
        go |= ImGui::InputTextWithHint("Name", "stored in the file's metadata", save_name, sizeof save_name,
                                       ImGuiInputTextFlags_EnterReturnsTrue);
        probe.rect("save_dialog/name", last_item_rect());
        const FileBrowser::Pick pick =
            save_browser.Draw(view.prefs->recent_folders, view.effects_home, 200.0f, thumbnails, probe, ImGui::GetTime());
        if (!pick.path.empty()) std::snprintf(save_path, sizeof save_path, "%s", pick.path.filename().string().c_str());
        const std::filesystem::path full = effect_file_path(save_path, save_browser.folder);
        ImGui::TextDisabled("Saves %s", full.string().c_str());
        probe.value("save_dialog/path", full.string());
        go |= ImGui::Button(replace_asked == full.string() ? "Replace" : "Save");
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        go = may_write(go, full, replace_asked);
        if (go) {
            act.save_effect(full, save_name);
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopupModal("Open effect", nullptr, flags)) {
        ImGui::TextUnformatted("A .neatfx file seeds a new generation: it in slot 1 and eight mutants.");
        bool go = path_field("Path", open_path, sizeof open_path, text_pending);
        const FileBrowser::Pick pick =
            open_browser.Draw(view.prefs->recent_folders, view.effects_home, 260.0f, thumbnails, probe, ImGui::GetTime());
        if (!pick.path.empty()) std::snprintf(open_path, sizeof open_path, "%s", pick.path.string().c_str());
        go |= pick.confirm;
        go |= ImGui::Button("Open");
        probe.rect("open_dialog/open", last_item_rect());
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        if (go) {
            act.open_effect(open_path);
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    if (ImGui::BeginPopupModal("Export", nullptr, flags)) {
        const int slot = view.target_slot;
        ImGui::Text("Candidate %d, rendered offscreen:", slot + 1);
        const int before = export_kind;
        ImGui::RadioButton("PNG", &export_kind, 0);
        ImGui::SameLine();
        ImGui::RadioButton("GIF", &export_kind, 1);
        probe.rect("export_dialog/gif", last_item_rect());
        ImGui::SameLine();
        ImGui::RadioButton("Flipbook (8x8 sprite sheet + .json)", &export_kind, 2);
        if (export_kind != before && slot >= 0) {
            const char* ext = export_kind == 0 ? ".png" : export_kind == 1 ? ".gif" : "-flipbook.png";
            std::snprintf(export_path, sizeof export_path, "%s", candidate_file_name(session, view.effects_folder, slot, ext).c_str());
        }
        bool go = path_field("Path", export_path, sizeof export_path, text_pending);
        ImGui::SetNextItemWidth(160.0f);
        ImGui::SliderInt(export_kind == 2 ? "Cell size" : "Size", &export_size, 64, export_kind == 2 ? 256 : 1024, "%d", ImGuiSliderFlags_AlwaysClamp);
        probe.rect("export_dialog/size", last_item_rect());
        if (export_kind == 1) {
            ImGui::SetNextItemWidth(160.0f);
            ImGui::SliderInt("Frames", &export_frames, 2, 240, "%d", ImGuiSliderFlags_AlwaysClamp);
            ImGui::SetNextItemWidth(160.0f);
            ImGui::SliderFloat("Fps", &export_fps, 5.0f, 50.0f, "%.0f", ImGuiSliderFlags_AlwaysClamp);
        }
        const std::filesystem::path full = full_path(export_path, view.effects_folder);
        ImGui::TextDisabled("%s", full.string().c_str());
        const exports::Request request = export_request(*this, view, full);
        const std::string invalid = exports::check_request(request);
        ImGui::BeginDisabled(!invalid.empty());
        go |= ImGui::Button(replace_asked == full.string() ? "Replace" : "Export");
        ImGui::EndDisabled();
        probe.rect("export_dialog/export", last_item_rect());
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        if (!invalid.empty()) ImGui::TextColored(kColourError, "%s", invalid.c_str());
        go = may_write(go && invalid.empty(), full, replace_asked);
        probe.value("export_dialog/replace", replace_asked == full.string());
        probe.value("export_dialog/path", export_path);
        probe.value("export_dialog/invalid", invalid);
        if (go && slot >= 0) {
            act.start_export(slot, request);
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    toward.Draw(session, view, act, probe);
    publish.Draw(view, act, probe);
}

void Dialogs::DrawExportProgress(const View& view, Actions& act, Probe& probe) {
    const exports::BackgroundExport& job = *view.export_job;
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
    if (ImGui::Button("Cancel##export")) act.cancel_export();
    ImGui::EndDisabled();
    probe.rect("export/cancel_button", last_item_rect());
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("stop the export; nothing is written");
}

}  // namespace neatfx::app
