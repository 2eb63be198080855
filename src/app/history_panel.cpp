/// The generation tree drawn as thumbnails with connectors (history_panel.h).
#include "app/history_panel.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/history_tree.h"
#include "app/style.h"
#include "app/words.h"

namespace neatfx::app {
namespace {

constexpr float kThumb = 40.0f;   // thumbnail side on screen, pixels
constexpr float kGutter = 14.0f;  // connector column per branch level
constexpr float kRowGap = 6.0f;

/// What a node's thumbnail shows: the first candidate picked in it (its last edit's), or the
/// one it keeps in slot 1 when nothing was picked.
const evo::EffectAsset& node_picture(const iec::Session& session, const TreeNode& n) {
    const iec::Generation& g = session.generation(n.latest);
    return g.candidates[static_cast<size_t>(g.selection.empty() ? 0 : std::clamp(g.selection[0], 0, iec::kCandidates - 1))];
}

/// The node's second line: edits, selection, stars by name, branches.
std::string node_details(const iec::Session& session, const TreeNode& n) {
    std::string out;
    const auto add = [&](const std::string& part) { out += (out.empty() ? "" : "  ") + part; };
    if (!n.edits.empty()) add(std::to_string(n.edits.size()) + (n.edits.size() == 1 ? " edit" : " edits"));
    std::string stars;
    int starred = 0;
    for (const iec::Favourite& f : session.favourites()) {
        if (f.generation != n.generation && std::find(n.edits.begin(), n.edits.end(), f.generation) == n.edits.end())
            continue;
        ++starred;
        stars += (stars.empty() ? "" : ", ") + (f.name.empty() ? "candidate " + std::to_string(f.slot + 1) : f.name);
    }
    if (starred > 0) add(std::string(starred == 1 ? "star: " : "stars: ") + stars);
    if (n.children > 1) add(std::to_string(n.children) + " branches");
    return out;
}

}  // namespace

void HistoryPanel::Draw(const iec::Session& session, Actions& act, Thumbnails& thumbnails, Probe& probe) {
    const auto entries = session.history_list();
    const std::vector<TreeNode> rows = history_tree(entries);
    ImGui::BeginDisabled(!session.can_undo());
    if (ImGui::Button("Undo")) act.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!session.can_redo());
    if (ImGui::Button("Redo")) act.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%zu generations, %zu edits", rows.size(), entries.size() - rows.size());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Click one to go back to it (right click: its edits); a new generation from there starts a branch.");
    ImGui::PopStyleColor();
    ImGui::Separator();
    probe.value("history/nodes", rows.size());

    ImGui::BeginChild("##generations", ImVec2(0, 0), false);
    const bool jump = follow_current && last_current != session.current();
    last_current = session.current();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float row_h = kThumb + kRowGap;
    const float line = ImGui::GetTextLineHeight();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImU32 dim = ImGui::GetColorU32(ImGuiCol_TextDisabled), accent = ImGui::GetColorU32(kColourAccent);
    const auto thumb_x = [&](const TreeNode& n) { return origin.x + kGutter * static_cast<float>(std::min(n.level, 12) + 1); };
    const auto top_y = [&](size_t r) { return origin.y + row_h * static_cast<float>(r); };

    // The connectors first, under the thumbnails: a first child hangs from its parent's left
    // side, a branch from its parent's bottom.
    for (size_t r = 0; r < rows.size(); ++r) {
        const TreeNode& n = rows[r];
        if (n.parent_row < 0) continue;
        const TreeNode& p = rows[static_cast<size_t>(n.parent_row)];
        const float x = thumb_x(n) - kGutter * 0.5f, y = top_y(r) + kThumb * 0.5f;
        const bool branch = n.level > p.level;
        const float y0 = branch ? top_y(static_cast<size_t>(n.parent_row)) + kThumb : top_y(static_cast<size_t>(n.parent_row)) + kThumb * 0.5f;
        const ImU32 c = n.on_current_path ? accent : dim;
        const float w = n.on_current_path ? 2.5f : 1.0f;
        if (!branch) dl->AddLine(ImVec2(x, y0), ImVec2(thumb_x(p), y0), c, w);
        dl->AddLine(ImVec2(x, y0), ImVec2(x, y), c, w);
        dl->AddLine(ImVec2(x, y), ImVec2(thumb_x(n), y), c, w);
    }

    const float right = origin.x + ImGui::GetContentRegionAvail().x;
    const auto width = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
    for (size_t r = 0; r < rows.size(); ++r) {
        const TreeNode& n = rows[r];
        const ImVec2 at(thumb_x(n), top_y(r));
        ImGui::SetCursorScreenPos(at);
        ImGui::PushID(n.generation);
        const ImVec2 size(std::max(right - at.x, kThumb), kThumb);
        if (ImGui::InvisibleButton("##node", size) && session.current() != n.latest) act.go_to(n.latest);
        const bool hovered = ImGui::IsItemHovered();
        probe.rect("history/rows/" + std::to_string(r), last_item_rect());
        probe.value("history/targets/" + std::to_string(r), n.latest);
        if (ImGui::BeginPopupContextItem("##edits")) {
            ImGui::TextDisabled("Go to:");
            if (ImGui::MenuItem(entries[static_cast<size_t>(n.generation)].label.c_str(), nullptr, n.generation == session.current()))
                act.go_to(n.generation);
            for (int g : n.edits) {
                if (ImGui::MenuItem(entries[static_cast<size_t>(g)].label.c_str(), nullptr, g == session.current())) act.go_to(g);
            }
            ImGui::EndPopup();
        }
        ImGui::PopID();
        if (n.current && jump) ImGui::SetScrollHereY(0.5f);
        if (!ImGui::IsRectVisible(at, ImVec2(at.x + size.x, at.y + size.y))) continue;

        const ImVec2 end(at.x + kThumb, at.y + kThumb);
        if (const unsigned tex = thumbnails.get(node_picture(session, n)); tex != 0) {
            dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), at, end, ImVec2(0, 1), ImVec2(1, 0));
        } else {
            dl->AddRectFilled(at, end, ImGui::GetColorU32(ImGuiCol_FrameBg));
        }
        if (n.current || hovered) dl->AddRect(at, end, n.current ? accent : dim, 0.0f, 0, n.current ? 2.5f : 1.0f);

        const float text_x = end.x + 6.0f, room = right - text_x - 4.0f;
        const std::string& label = entries[static_cast<size_t>(n.generation)].label;
        const std::string details = node_details(session, n);
        dl->AddText(ImVec2(text_x, at.y + 2.0f), n.current ? accent : ImGui::GetColorU32(ImGuiCol_Text),
                    fit_text(label, room, width).c_str());
        if (!details.empty())
            dl->AddText(ImVec2(text_x, at.y + 4.0f + line), ImGui::GetColorU32(kColourCaption), fit_text(details, room, width).c_str());
        if (hovered) {
            ImGui::SetTooltip("%s%s%s\n%s", label.c_str(), details.empty() ? "" : "\n", details.c_str(),
                              n.edits.empty() ? "Click to go back to it." : "Click to go back to it after its edits; right click to choose an edit.");
        }
    }
    ImGui::SetCursorScreenPos(ImVec2(origin.x, top_y(rows.size())));
    ImGui::Dummy(ImVec2(1.0f, 1.0f));
    ImGui::EndChild();
}

}  // namespace neatfx::app
