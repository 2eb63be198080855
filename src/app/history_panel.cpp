/// The generation tree as a list, indented where it branches (history_panel.h).
#include "app/history_panel.h"

#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/style.h"
#include "app/words.h"

namespace neatfx::app {

void HistoryPanel::Draw(const iec::Session& session, Actions& act) {
    const auto entries = session.history_list();
    int bred = 0;  // generations a designer made: edits fold into the generation they changed
    for (const auto& e : entries) bred += session.generation(e.index).origin != iec::Origin::Edit ? 1 : 0;
    ImGui::BeginDisabled(!session.can_undo());
    if (ImGui::Button("Undo")) act.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!session.can_redo());
    if (ImGui::Button("Redo")) act.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%d generations, %zu edits", bred, entries.size() - static_cast<size_t>(bred));
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Pick one to go back to it; a new generation from there starts a branch.");
    ImGui::PopStyleColor();
    ImGui::Separator();

    // Branch level: a child that is not its parent's first child starts a new branch; an edit
    // sits one step in under the generation it changed.
    std::vector<int> level(entries.size(), 0), first_child(entries.size(), -1), children(entries.size(), 0);
    for (const auto& e : entries) {
        if (e.parent < 0 || e.parent >= static_cast<int>(entries.size())) continue;
        auto p = static_cast<size_t>(e.parent);
        ++children[p];
        if (first_child[p] < 0) first_child[p] = e.index;
        const bool edit = session.generation(e.index).origin == iec::Origin::Edit;
        level[static_cast<size_t>(e.index)] = level[p] + (first_child[p] == e.index && !edit ? 0 : 1);
    }

    ImGui::BeginChild("##generations", ImVec2(0, 0), false);
    const bool jump = follow_current && last_current != session.current();
    last_current = session.current();
    const float line = ImGui::GetTextLineHeight();
    for (const auto& e : entries) {
        const auto i = static_cast<size_t>(e.index);
        const float indent = 14.0f * static_cast<float>(std::min(level[i], 12));
        if (indent > 0) ImGui::Indent(indent);
        const iec::Generation& g = session.generation(e.index);
        // Two lines, each fitted to the panel: the label, then selection, stars (by name) and branches.
        std::string details;
        if (!g.selection.empty()) details += std::to_string(g.selection.size()) + " selected";
        std::string stars;
        int starred = 0;
        for (const iec::Favourite& f : session.favourites()) {
            if (f.generation != e.index) continue;
            ++starred;
            stars += (stars.empty() ? "" : ", ") + (f.name.empty() ? "candidate " + std::to_string(f.slot + 1) : f.name);
        }
        if (starred > 0) details += (details.empty() ? "" : "  ") + std::string(starred == 1 ? "star: " : "stars: ") + stars;
        if (children[i] > 1) details += (details.empty() ? "" : "  ") + std::to_string(children[i]) + " branches";
        const float room = ImGui::GetContentRegionAvail().x - 8.0f;
        const auto width = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
        const ImVec2 at = ImGui::GetCursorScreenPos();
        ImGui::PushID(e.index);
        const float height = details.empty() ? line : 2.0f * line + 2.0f;
        if (ImGui::Selectable("##row", e.current, 0, ImVec2(0, height)) && !e.current) act.go_to(e.index);
        ImGui::PopID();
        if (e.current && jump) ImGui::SetScrollHereY(0.5f);
        ImDrawList* dl = ImGui::GetWindowDrawList();
        dl->AddText(at, ImGui::GetColorU32(e.current ? kColourAccent : ImGui::GetStyleColorVec4(ImGuiCol_Text)),
                    fit_text(e.label, room, width).c_str());
        if (!details.empty())
            dl->AddText(ImVec2(at.x, at.y + line + 2.0f), ImGui::GetColorU32(kColourCaption), fit_text(details, room, width).c_str());
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s%s%s\n%s", e.label.c_str(), details.empty() ? "" : "\n", details.c_str(),
                              g.source.empty() ? "click to go back to it" : g.source.c_str());
        }
        if (indent > 0) ImGui::Unindent(indent);
    }
    ImGui::EndChild();
}

}  // namespace neatfx::app
