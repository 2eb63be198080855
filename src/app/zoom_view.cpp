/// Zoom mode: one candidate large with an orbit camera, and its network (zoom_view.h).
#include "app/zoom_view.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/network_graph.h"
#include "app/style.h"
#include "app/words.h"
#include "neat/activation.h"
#include "render/framing.h"

namespace neatfx::app {

namespace {

ImU32 rgba(int r, int g, int b, float a) { return IM_COL32(r, g, b, static_cast<int>(std::clamp(a, 0.0f, 1.0f) * 255.0f)); }

/// Fill colour of a node: inputs cool blue, bias grey, hidden violet; outputs by what they
/// drive (velocity teal, R red, G green, B blue, the rest amber).
ImU32 node_colour(const GraphNode& n) {
    switch (n.kind) {
        case neat::NodeKind::Input: return rgba(70, 130, 230, 1.0f);
        case neat::NodeKind::Bias: return rgba(140, 140, 150, 1.0f);
        case neat::NodeKind::Hidden: return rgba(170, 110, 230, 1.0f);
        case neat::NodeKind::Output: break;
    }
    if (n.label == "R") return rgba(235, 70, 70, 1.0f);
    if (n.label == "G") return rgba(70, 210, 90, 1.0f);
    if (n.label == "B") return rgba(80, 120, 255, 1.0f);
    if (!n.label.empty() && n.label[0] == 'V') return rgba(60, 200, 200, 1.0f);
    return rgba(235, 170, 60, 1.0f);
}

}  // namespace

void DrawNetwork(const fx::CheckedEffect& effect, const GraphLayout& g, float w, float h, bool show_disabled,
                 float weak_links, Probe& probe) {
    const double min_weight = std::clamp(weak_links, 0.0f, 1.0f) * g.max_abs_weight;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 p1(p0.x + w, p0.y + h);
    probe.rect("graph", {p0.x, p0.y, w, h});
    ImGui::InvisibleButton("##network", ImVec2(std::max(w, 1.0f), std::max(h, 1.0f)));
    const bool hovered = ImGui::IsItemHovered();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, p1, rgba(16, 17, 23, 1.0f), 6.0f);
    dl->PushClipRect(p0, p1, true);

    const float line = ImGui::GetTextLineHeight();
    const std::string act = "hidden activation: " + std::string(neat::activation_name(effect->genome.hidden_activation)) +
                            (effect->genome.per_node_activation ? " (per node)" : "");
    ImGui::PushFont(bold_font());
    dl->AddText(ImVec2(p0.x + 10, p0.y + 8), ImGui::GetColorU32(kColourActivation), act.c_str());
    ImGui::PopFont();
    const std::string sizes = std::to_string(effect->genome.num_hidden()) + " hidden, " +
                              std::to_string(effect->genome.num_enabled_connections()) + " of " +
                              std::to_string(effect->genome.connections.size()) + " connections enabled";
    dl->AddText(ImVec2(p0.x + 10, p0.y + 10 + line), ImGui::GetColorU32(kColourCaption), sizes.c_str());

    const float radius = std::clamp(std::min(w, h) * 0.028f, 7.0f, 15.0f);
    const float mx = radius + 24.0f;
    const float top = p0.y + 3.5f * line + 28.0f + radius;       // room for the header and two rows of input labels
    const float bottom = p1.y - 2.0f * line - 14.0f - radius;     // two rows of output labels
    const float iw = std::max(w - 2 * mx, 1.0f), ih = std::max(bottom - top, 1.0f);
    auto pos = [&](const GraphNode& n) { return ImVec2(p0.x + mx + n.x * iw, top + n.y * ih); };

    const ImVec2 mouse = ImGui::GetMousePos();

    // A hovered output: what drives it is drawn bright, the rest faint.
    // A node under the mouse wins over the edges that meet at it.
    int hot_node = -1;
    if (hovered) {
        for (size_t i = 0; i < g.nodes.size(); ++i) {
            const ImVec2 c = pos(g.nodes[i]);
            if (std::hypot(mouse.x - c.x, mouse.y - c.y) <= radius + 2.0f) hot_node = static_cast<int>(i);
        }
    }
    const int hot = hovered && hot_node < 0
                        ? edge_near(g, mouse.x - (p0.x + mx), mouse.y - top, 6.0f, iw, ih, show_disabled, min_weight)
                        : -1;
    const bool tracing = hot_node >= 0 && g.nodes[static_cast<size_t>(hot_node)].kind == neat::NodeKind::Output;
    const std::vector<bool> driving = tracing ? edges_driving(g, hot_node) : std::vector<bool>();

    // Edges: disabled first (faint), then enabled weakest to strongest, the hovered one last.
    std::vector<int> order(g.edges.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const auto& ea = g.edges[static_cast<size_t>(a)];
        const auto& eb = g.edges[static_cast<size_t>(b)];
        if (ea.enabled != eb.enabled) return !ea.enabled;
        return std::abs(ea.weight) < std::abs(eb.weight);
    });
    const double wmax = std::max(g.max_abs_weight, 1e-6);
    for (int i : order) {
        const GraphEdge& e = g.edges[static_cast<size_t>(i)];
        if ((!e.enabled && !show_disabled) || !(std::abs(e.weight) >= min_weight)) continue;
        const ImVec2 a = pos(g.nodes[static_cast<size_t>(e.from)]), b = pos(g.nodes[static_cast<size_t>(e.to)]);
        const float m = static_cast<float>(std::min(std::abs(e.weight) / wmax, 1.0));
        ImU32 c;
        float thick;
        if (!e.enabled) {
            c = rgba(150, 150, 160, 0.18f);
            thick = 1.0f;
        } else {
            const float alpha = tracing && !driving[static_cast<size_t>(i)] ? 0.08f : 0.35f + 0.6f * m;
            c = e.weight >= 0 ? rgba(255, 165, 60, alpha) : rgba(80, 160, 255, alpha);
            thick = 1.0f + 4.5f * m + (tracing && driving[static_cast<size_t>(i)] ? 1.0f : 0.0f);
        }
        if (i == hot) {
            c = rgba(255, 255, 255, 1.0f);
            thick += 1.5f;
        }
        dl->AddLine(a, b, c, thick);
    }

    // Nodes and labels in words (cut to the room between neighbours; the tooltip has them
    // whole): inputs labelled above, outputs below, hidden beside.
    // Neighbours' labels alternate between two lines, so each has the room of two gaps.
    std::vector<size_t> top_row, bottom_row;
    for (size_t i = 0; i < g.nodes.size(); ++i) {
        if (g.nodes[i].kind == neat::NodeKind::Output) bottom_row.push_back(i);
        else if (g.nodes[i].kind != neat::NodeKind::Hidden) top_row.push_back(i);
    }
    std::vector<int> stagger(g.nodes.size(), 0);
    for (auto* row : {&top_row, &bottom_row}) {
        std::sort(row->begin(), row->end(), [&](size_t a, size_t b) { return g.nodes[a].x < g.nodes[b].x; });
        for (size_t k = 0; k < row->size(); ++k) stagger[(*row)[k]] = static_cast<int>(k % 2);
    }
    const auto text_width = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
    for (size_t i = 0; i < g.nodes.size(); ++i) {
        const GraphNode& n = g.nodes[i];
        const ImVec2 c = pos(n);
        dl->AddCircleFilled(c, radius + 2.0f, rgba(10, 10, 14, 1.0f));
        dl->AddCircleFilled(c, radius, node_colour(n));
        dl->AddCircle(c, radius, rgba(255, 255, 255, 0.35f), 0, 1.2f);
        const size_t row = n.kind == neat::NodeKind::Output ? bottom_row.size() : top_row.size();
        const float room = 2.0f * iw / static_cast<float>(std::max<size_t>(row, 2) - 1) - 10.0f;
        const float shift = static_cast<float>(stagger[i]) * line;
        const std::string words = port_by_name(n.label) != nullptr ? port_words(n.label) : n.label;
        const std::string shown = n.kind == neat::NodeKind::Hidden || text_width(words) <= room ? words
                                  : text_width(n.label) >= room                               ? n.label
                                                                          : fit_text(words, room, text_width);
        const ImVec2 ts = ImGui::CalcTextSize(shown.c_str());
        ImVec2 t;
        if (n.kind == neat::NodeKind::Output) t = ImVec2(c.x - ts.x * 0.5f, c.y + radius + 4.0f + shift);
        else if (n.kind == neat::NodeKind::Hidden) t = ImVec2(c.x + radius + 4.0f, c.y - ts.y * 0.5f);
        else t = ImVec2(c.x - ts.x * 0.5f, c.y - radius - 4.0f - ts.y - shift);
        dl->AddText(t, rgba(225, 228, 235, n.kind == neat::NodeKind::Hidden ? 0.6f : 1.0f), shown.c_str());
    }
    dl->PopClipRect();

    if (hot >= 0) {
        const GraphEdge& e = g.edges[static_cast<size_t>(hot)];
        const double share = std::abs(e.weight) / std::max(g.max_abs_weight, 1e-9);
        const char* strength = share > 0.66 ? "a strong link" : share > 0.33 ? "a medium link" : "a weak link";
        ImGui::SetTooltip("%s -> %s\n%s: %s%s", port_words(g.nodes[static_cast<size_t>(e.from)].label).c_str(),
                          port_words(g.nodes[static_cast<size_t>(e.to)].label).c_str(), strength,
                          e.weight >= 0 ? "more of one gives more of the other" : "more of one gives less of the other",
                          e.enabled ? "" : " (switched off)");
    } else if (hot_node >= 0) {
        const GraphNode& n = g.nodes[static_cast<size_t>(hot_node)];
        const char* kind = n.kind == neat::NodeKind::Input ? "input" : n.kind == neat::NodeKind::Bias ? "bias"
                           : n.kind == neat::NodeKind::Output ? "output" : "hidden";
        const fx::PortInfo* port = port_by_name(n.label);
        const std::string help = port != nullptr ? "\n" + std::string(port->help) : std::string();
        const std::string summary = tracing ? "\n" + output_summary(g, hot_node, &port_words) : std::string();
        ImGui::SetTooltip("%s (%s, %s)%s%s", port_words(n.label).c_str(), n.label.c_str(), kind, help.c_str(), summary.c_str());
    }
}

render::OrbitCamera ZoomView::home(const Candidates& candidates, int slot, float aspect) {
    const std::string& key = candidates[slot].key;
    if (home_.key != key || std::abs(home_.aspect - aspect) > 1e-3f) {
        home_.key = key;
        home_.aspect = aspect;
        home_.camera = render::frame_bounds(candidates[slot].own, render::kDefaultFovDeg, std::clamp(aspect, 0.2f, 5.0f));
    }
    return home_.camera;
}

void ZoomView::Draw(const iec::Session& session, const View& view, Stage& stage, Actions& act, Probe& probe) {
    const int slot = view.zoom_slot;
    const iec::Caption cap = session.caption(slot);
    if (ImGui::Button("< Back (Esc)")) act.unzoom();
    ImGui::SameLine();
    const bool reset_view = ImGui::Button("Reset view");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to the starting camera (or double-click the effect)");
    ImGui::SameLine();
    const bool selected = session.is_selected(slot);
    if (ImGui::Button(selected ? "Deselect" : "Select as parent")) act.select(slot, true);
    ImGui::SameLine();
    ImGui::Checkbox("Switched-off links", &show_disabled);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Also draw the links a mutation switched off (faint); they can come back in offspring");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    float percent = weak_links * 100.0f;
    if (ImGui::SliderFloat("##weak", &percent, 0.0f, 90.0f, percent <= 0.0f ? "all links" : "hide below %.0f%%",
                           ImGuiSliderFlags_AlwaysClamp))
        weak_links = percent / 100.0f;
    probe.rect("fields/weak_links", last_item_rect());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Hide the links weaker than this share of the strongest one, to see what matters");
    ImGui::SameLine();
    const fx::Effect& shown_effect = session.candidate(slot).effect.get();
    const std::string sees = "sees " + inputs_phrase(fx::effect_layout(shown_effect));
    ImGui::TextDisabled("  candidate %d  |  %s  |  %s", slot + 1, spaced(cap.shape).c_str(), sees.c_str());

    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float gap = 8.0f;
    const float effect_w = std::floor((avail.x - gap) * 0.58f);
    const float net_w = avail.x - gap - effect_w;

    // The effect, large: drag orbits, the wheel zooms.
    const ImVec2 e0 = ImGui::GetCursorScreenPos();
    probe.rect("effect_view", {e0.x, e0.y, effect_w, avail.y});
    const float aspect = effect_w / std::max(avail.y, 1.0f);
    if (reframe_ || reset_view) {
        camera_ = home(stage.candidates, slot, aspect);
        reframe_ = false;
    }
    ImGui::InvisibleButton("##effect", ImVec2(std::max(effect_w, 1.0f), std::max(avail.y, 1.0f)));
    render::OrbitCamera& cam = camera_;
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f)) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        cam.yaw_deg -= d.x * 0.4f;
        cam.pitch_deg = std::clamp(cam.pitch_deg + d.y * 0.4f, -89.0f, 89.0f);
    }
    if (ImGui::IsItemHovered() && ImGui::GetIO().MouseWheel != 0.0f) {
        cam.distance = std::clamp(cam.distance * std::pow(0.88f, ImGui::GetIO().MouseWheel), 0.2f, 500.0f);
    }
    if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) cam = home(stage.candidates, slot, aspect);
    probe.value("zoom_camera", {cam.yaw_deg, cam.pitch_deg, cam.distance, cam.target.x, cam.target.y, cam.target.z});
    const unsigned tex = stage.candidates.render(slot, static_cast<int>(effect_w), static_cast<int>(avail.y), view.prefs->background,
                                                 view.style, stage.renderer, &target_, &cam);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 e1(e0.x + effect_w, e0.y + avail.y);
    if (tex != 0) {
        dl->AddImageRounded(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), e0, e1, ImVec2(0, 1), ImVec2(1, 0),
                            IM_COL32_WHITE, 6.0f);
    }
    if (selected) dl->AddRect(e0, e1, ImGui::GetColorU32(kColourAccent), 6.0f, 0, 2.5f);
    dl->AddText(ImVec2(e0.x + 10, e1.y - ImGui::GetTextLineHeight() - 8), IM_COL32(255, 255, 255, 110),
                "drag: orbit   wheel: zoom   double-click: reset view");

    ImGui::SameLine(0.0f, gap);
    const fx::CheckedEffect& effect = session.candidate(slot).effect;
    if (graph_.key != stage.candidates[slot].key || graph_.key.empty()) {  // laid out once per effect
        graph_.key = stage.candidates[slot].key;
        graph_.layout = layout_network(effect->genome, fx::effect_layout(effect.get()));
    }
    DrawNetwork(effect, graph_.layout, net_w, avail.y, show_disabled, weak_links, probe);
}

}  // namespace neatfx::app
