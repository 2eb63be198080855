/// The generation tree as a list, indented where it branches (history_panel.h).
#include "app/history_panel.h"

#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/style.h"

namespace neatfx::app {

void HistoryPanel::Draw(const iec::Session& session, Actions& act) {
    const auto entries = session.history_list();
    ImGui::BeginDisabled(!session.can_undo());
    if (ImGui::Button("Undo")) act.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!session.can_redo());
    if (ImGui::Button("Redo")) act.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%zu generations", entries.size());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Pick one to go back to it; a new generation from there starts a branch.");
    ImGui::PopStyleColor();
    ImGui::Separator();

    // Branch level: a child that is not its parent's first child starts a new branch.
    std::vector<int> level(entries.size(), 0), first_child(entries.size(), -1), children(entries.size(), 0);
    for (const auto& e : entries) {
        if (e.parent < 0 || e.parent >= static_cast<int>(entries.size())) continue;
        auto p = static_cast<size_t>(e.parent);
        ++children[p];
        if (first_child[p] < 0) first_child[p] = e.index;
        level[static_cast<size_t>(e.index)] = level[p] + (first_child[p] == e.index ? 0 : 1);
    }

    ImGui::BeginChild("##generations", ImVec2(0, 0), false);
    const bool jump = follow_current && last_current != session.current();
    last_current = session.current();
    for (const auto& e : entries) {
        const auto i = static_cast<size_t>(e.index);
        const float indent = 14.0f * static_cast<float>(std::min(level[i], 12));
        if (indent > 0) ImGui::Indent(indent);
        const iec::Generation& g = session.generation(e.index);
        std::string row = e.label;
        if (!g.selection.empty()) row += "  [" + std::to_string(g.selection.size()) + " selected]";
        int stars = 0;
        for (const iec::Favourite& f : session.favourites()) stars += f.generation == e.index ? 1 : 0;
        if (stars > 0) row += "  (" + std::to_string(stars) + (stars == 1 ? " star)" : " stars)");
        if (children[i] > 1) row += "  (" + std::to_string(children[i]) + " branches)";
        row += "##gen" + std::to_string(e.index);
        if (e.current) ImGui::PushStyleColor(ImGuiCol_Text, kColourAccent);
        if (ImGui::Selectable(row.c_str(), e.current) && !e.current) act.go_to(e.index);
        if (e.current) {
            ImGui::PopStyleColor();
            if (jump) ImGui::SetScrollHereY(0.5f);
        }
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s\n%s", e.label.c_str(), g.source.empty() ? "click to go back to it" : g.source.c_str());
        }
        if (indent > 0) ImGui::Unindent(indent);
    }
    ImGui::EndChild();
}

}  // namespace neatfx::app
