/// The favourites list (favourites_panel.h).
#include "app/favourites_panel.h"

#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/style.h"

namespace neatfx::app {

void FavouritesPanel::Draw(const iec::Session& session, Actions& act, Probe& probe) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Click the star in a cell's corner (or press F) to keep a candidate here. "
                       "Stars are saved with the session.");
    ImGui::PopStyleColor();
    ImGui::Separator();
    // A copy: a click below may remove a star while the list is drawn.
    const std::vector<iec::Favourite> favs(session.favourites().begin(), session.favourites().end());
    if (favs.empty()) ImGui::TextDisabled("No favourites yet.");
    for (const iec::Favourite& f : favs) {
        const auto key = std::make_pair(f.generation, f.slot);
        ImGui::PushID(f.generation * 16 + f.slot);
        const bool here = f.generation == session.current();
        ImGui::PushFont(bold_font());
        ImGui::TextColored(here ? kColourAccent : kColourCaption, "%s, candidate %d",
                           session.label(f.generation).c_str(), f.slot + 1);
        ImGui::PopFont();
        char buf[256];
        const auto d = drafts.find(key);
        std::snprintf(buf, sizeof buf, "%s", d != drafts.end() ? d->second.c_str() : f.name.c_str());
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::InputTextWithHint("##name", "name it (e.g. campfire)", buf, sizeof buf)) drafts[key] = buf;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Type a name; Enter or clicking elsewhere keeps it");
        probe.rect("fields/favourite_" + std::to_string(f.generation) + "_" + std::to_string(f.slot), last_item_rect());
        if (ImGui::IsItemDeactivated() && drafts.count(key) != 0) {
            const std::string name = drafts[key];
            drafts.erase(key);
            act.rename_favourite(f.generation, f.slot, name);
        }
        if (ImGui::Button("Show")) {
            if (!here) act.go_to(f.generation);
            act.select(f.slot, false);
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Go back to its generation and pick it");
        ImGui::SameLine();
        if (ImGui::Button("Remove star")) {
            drafts.erase(key);
            act.unstar(f.generation, f.slot);
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("It stays in the history; only the star goes");
        ImGui::Separator();
        ImGui::PopID();
    }
}

}  // namespace neatfx::app
