/// The Library tab (library_panel.h).
#include "app/library_panel.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/style.h"

namespace neatfx::app {

bool library_row(const char* id, unsigned tex, const std::string& title, const std::string& detail, const char* tip,
                 Probe& probe, const std::string& probe_id) {
    constexpr float kPicture = 40.0f;
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const bool clicked = ImGui::Selectable(id, false, 0, ImVec2(0, kPicture));
    probe.rect(probe_id, last_item_rect());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 end(at.x + kPicture, at.y + kPicture);
    if (tex != 0) dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), at, end, ImVec2(0, 1), ImVec2(1, 0));
    else dl->AddRectFilled(at, end, ImGui::GetColorU32(ImGuiCol_FrameBg));
    const float line = ImGui::GetTextLineHeight();
    dl->AddText(ImVec2(end.x + 8.0f, at.y + 2.0f), ImGui::GetColorU32(ImGuiCol_Text), title.c_str());
    dl->AddText(ImVec2(end.x + 8.0f, at.y + 4.0f + line), ImGui::GetColorU32(kColourCaption), detail.c_str());
    return clicked;
}

std::filesystem::path presets_folder() {
    if (const char* env = std::getenv("NEATFX_PRESETS_DIR"); env != nullptr && env[0] != '\0') return env;
    return NEATFX_PRESETS_DIR;
}

void LibraryPanel::Draw(const iec::Session& session, const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Click one to start from it: it goes in slot 1 of a new generation with eight variations.");
    ImGui::PopStyleColor();
    const double now = ImGui::GetTime();
    if (listed_at < 0.0 || now - listed_at > 3.0) {
        presets = list_folder(presets_folder(), "");
        listed_at = now;
    }

    int presets_shown = 0;
    if (ImGui::CollapsingHeader("Presets", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const FolderEntry& e : presets.entries) {
            if (e.folder) continue;
            const std::filesystem::path path = presets.folder / e.name;
            bool unreadable = false;
            const unsigned tex = thumbnails.file(path, &unreadable);
            ImGui::PushID(e.name.c_str());
            if (library_row("##preset", tex, path.stem().string(), unreadable ? "cannot be read" : "preset",
                            "Start from this preset", probe, "library/presets/" + std::to_string(presets_shown++)))
                act.open_preset(path);
            ImGui::PopID();
        }
        if (presets_shown == 0) ImGui::TextDisabled("No presets in %s", presets.folder.string().c_str());
    }
    const auto favs = session.favourites();
    if (ImGui::CollapsingHeader("Stars", ImGuiTreeNodeFlags_DefaultOpen)) {
        const std::vector<iec::Favourite> list(favs.begin(), favs.end());  // a click may change the session
        for (size_t i = 0; i < list.size(); ++i) {
            const iec::Favourite& f = list[i];
            const evo::EffectAsset& asset = session.generation(f.generation).candidates[static_cast<size_t>(f.slot)];
            ImGui::PushID(static_cast<int>(i));
            const std::string title = f.name.empty() ? "candidate " + std::to_string(f.slot + 1) : f.name;
            if (library_row("##star", thumbnails.get(asset), title, session.label(f.generation),
                            "Start a new generation from this star", probe, "library/stars/" + std::to_string(i)))
                act.seed_from_star(f.generation, f.slot);
            ImGui::PopID();
        }
        if (list.empty()) ImGui::TextDisabled("No stars yet: the star in a cell's corner, or F.");
    }
    if (ImGui::CollapsingHeader("Recent files", ImGuiTreeNodeFlags_DefaultOpen)) {
        const std::vector<std::string> recent = view.prefs->recent_files;  // opening one reorders them
        for (size_t i = 0; i < recent.size(); ++i) {
            const std::filesystem::path path = recent[i];
            bool unreadable = false;
            const unsigned tex = thumbnails.file(path, &unreadable);
            ImGui::PushID(static_cast<int>(i));
            if (library_row("##recent", tex, path.stem().string(), unreadable ? "cannot be read" : path.parent_path().string(),
                            path.string().c_str(), probe, "library/recent/" + std::to_string(i)))
                act.open_effect(path);
            ImGui::PopID();
        }
        if (recent.empty()) ImGui::TextDisabled("Effects you open or save appear here.");
    }
    probe.value("library/preset_count", presets_shown);
    probe.value("library/star_count", favs.size());
    probe.value("library/recent_count", view.prefs->recent_files.size());
}

}  // namespace neatfx::app
