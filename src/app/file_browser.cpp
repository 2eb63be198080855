/// The file browser widget (file_browser.h).
#include "app/file_browser.h"

#include <cstdint>

#include <imgui.h>

#include "app/style.h"

namespace neatfx::app {
namespace {

constexpr float kRowPicture = 32.0f;  // a listed effect's thumbnail, pixels

}  // namespace

void FileBrowser::go(const std::filesystem::path& to) {
    folder = to;
    listed_at = -1.0;
}

FileBrowser::Pick FileBrowser::Draw(const std::vector<std::string>& recent, const std::filesystem::path& home, float height,
                                    Thumbnails& thumbnails, Probe& probe, double now) {
    Pick pick;
    if (folder.empty()) go(home);
    if (listed_at < 0.0 || listed_filter != filter || now - listed_at > 2.0) {
        listing = list_folder(folder, filter);
        listed_filter = filter;
        listed_at = now;
    }

    if (ImGui::Button("Up") && folder.has_parent_path() && folder.parent_path() != folder) go(folder.parent_path());
    probe.rect("browser/up", last_item_rect());
    ImGui::SameLine();
    if (ImGui::Button("Effects folder")) go(home);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(200.0f);
    if (ImGui::BeginCombo("##recent", "Recent folders", ImGuiComboFlags_HeightLarge)) {
        for (const std::string& r : recent) {
            if (ImGui::Selectable(r.c_str(), r == folder.string())) go(r);
        }
        if (recent.empty()) ImGui::TextDisabled("none yet");
        ImGui::EndCombo();
    }
    probe.rect("browser/recent", last_item_rect());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150.0f);
    ImGui::InputTextWithHint("##filter", "filter names", filter, sizeof filter);
    probe.rect("browser/filter", last_item_rect());
    ImGui::TextDisabled("%s", folder.string().c_str());
    probe.value("browser/folder", folder.string());

    ImGui::BeginChild("##browser", ImVec2(520.0f, height), true);
    if (!listing.error.empty()) ImGui::TextColored(kColourError, "%s", listing.error.c_str());
    int shown_files = 0;
    for (size_t i = 0; i < listing.entries.size(); ++i) {
        const FolderEntry& e = listing.entries[i];
        ImGui::PushID(static_cast<int>(i));
        const std::filesystem::path full = folder / e.name;
        if (e.folder) {
            if (ImGui::Selectable((e.name + "/").c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) go(full);
            probe.rect("browser/folders/" + e.name, last_item_rect());
        } else {
            const ImVec2 at = ImGui::GetCursorScreenPos();
            const bool clicked = ImGui::Selectable("##file", false, ImGuiSelectableFlags_AllowDoubleClick,
                                                   ImVec2(0, kRowPicture));
            probe.rect("browser/files/" + std::to_string(shown_files++), last_item_rect());
            if (clicked) {
                pick.path = full;
                pick.confirm = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
            }
            ImDrawList* dl = ImGui::GetWindowDrawList();
            const ImVec2 end(at.x + kRowPicture, at.y + kRowPicture);
            if (ImGui::IsRectVisible(at, end)) {
                bool unreadable = false;
                const unsigned tex = thumbnails.file(full, &unreadable);
                if (tex != 0) dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), at, end, ImVec2(0, 1), ImVec2(1, 0));
                else dl->AddRectFilled(at, end, ImGui::GetColorU32(ImGuiCol_FrameBg));
                dl->AddText(ImVec2(end.x + 8.0f, at.y + (kRowPicture - ImGui::GetTextLineHeight()) * 0.5f),
                            ImGui::GetColorU32(unreadable ? ImGuiCol_TextDisabled : ImGuiCol_Text),
                            (e.name + (unreadable ? "  (cannot be read)" : "")).c_str());
            }
        }
        ImGui::PopID();
    }
    if (listing.entries.empty() && listing.error.empty())
        ImGui::TextDisabled(filter[0] != '\0' ? "Nothing here matches the filter." : "No folders or .neatfx effects here.");
    if (listing.truncated) ImGui::TextDisabled("Only the first %zu are listed: type a filter.", kMaxListed);
    ImGui::EndChild();
    probe.value("browser/file_count", shown_files);
    return pick;
}

}  // namespace neatfx::app
