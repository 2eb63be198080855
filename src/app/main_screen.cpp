/// The 3x3 grid of live candidates with captions, stars and the first-run hint (main_screen.h).
#include "app/main_screen.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include <imgui.h>

#include "app/style.h"
#include "app/words.h"
#include "fx/layout.h"

namespace neatfx::app {

namespace {

constexpr float kGap = 8.0f;
constexpr float kStarRadius = 9.0f;

ImU32 col(const ImVec4& c, float alpha = 1.0f) { return ImGui::GetColorU32(ImVec4(c.x, c.y, c.z, c.w * alpha)); }

bool inside(const Click& c, ImVec2 a, ImVec2 b) { return c.x >= a.x && c.x < b.x && c.y >= a.y && c.y < b.y; }

float text_width(const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; }

/// The caption's hover text: every detail in words.
std::string caption_details(const iec::Session& session, const std::string& look, int slot) {
    const fx::Effect& e = session.candidate(slot).effect.get();
    const neat::Activation a = e.genome.hidden_activation;
    std::string t = "Candidate " + std::to_string(slot + 1) + ": " + look + "\n";
    t += "Function: " + spaced(neat::activation_name(a)) + " (" + std::string(activation_look(a)) + ")";
    if (e.genome.per_node_activation) t += ", per node";
    t += "\n  " + std::string(activation_help(a)) + "\n";
    t += "Spawn shape: " + spaced(fx::shape_name(e.settings.shape)) + "\n";
    t += "The network sees " + inputs_phrase(fx::effect_layout(e)) + "\n";
    t += std::to_string(e.genome.num_hidden()) + " hidden nodes, " + std::to_string(e.genome.num_enabled_connections()) +
         " links";
    return t;
}

void draw_hint(const iec::Session& session, const View& view, Probe& probe, ImVec2 origin, ImVec2 avail) {
    if (view.prefs->hint_done || view.mode != Mode::Grid) return;
    const std::string hint = session.selection().empty()
                      ? "Click the effect you like, then press N"
                      : "Now press N (or New generation) for nine variations of it";
    const char* more = session.selection().empty() ? "Ctrl-click several to cross them.  F1: every key."
                                                       : "Pick again any time; Ctrl+Z goes back.";
    ImGui::PushFont(bold_font());
    const ImVec2 ts = ImGui::CalcTextSize(hint.c_str());
    ImGui::PopFont();
    const ImVec2 ms = ImGui::CalcTextSize(more);
    const float w = std::max(ts.x, ms.x) + 36.0f, h = ts.y + ms.y + 26.0f;
    const ImVec2 c(origin.x + avail.x * 0.5f, origin.y + avail.y * 0.5f);
    const ImVec2 p0(c.x - w * 0.5f, c.y - h * 0.5f), p1(c.x + w * 0.5f, c.y + h * 0.5f);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, p1, IM_COL32(12, 14, 22, 225), 8.0f);
    dl->AddRect(p0, p1, col(kColourAccent, 0.9f), 8.0f, 0, 2.0f);
    ImGui::PushFont(bold_font());
    dl->AddText(ImVec2(c.x - ts.x * 0.5f, p0.y + 9.0f), col(kColourAccent), hint.c_str());
    ImGui::PopFont();
    dl->AddText(ImVec2(c.x - ms.x * 0.5f, p0.y + 15.0f + ts.y), col(kColourCaption, 0.9f), more);
    probe.value("hint", hint);
    probe.rect("hint_box", {p0.x, p0.y, w, h});
}

}  // namespace

void MainScreen::Draw(const iec::Session& session, const View& view, Stage& stage, Actions& act, Probe& probe) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float line = ImGui::GetTextLineHeight();
    const float caption_h = line * 2.0f + 10.0f;
    const float cell_w = std::max(32.0f, (avail.x - 2 * kGap) / 3.0f);
    const float cell_h = std::max(48.0f, (avail.y - 2 * kGap) / 3.0f);
    const float image_h = std::max(16.0f, cell_h - caption_h);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const bool hovered_window = ImGui::IsWindowHovered() && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId);
    const ImVec2 mouse = ImGui::GetMousePos();
    hovered = -1;

    for (int slot = 0; slot < iec::kCandidates; ++slot) {
        const int row = slot / 3, column = slot % 3;
        const ImVec2 p0(origin.x + static_cast<float>(column) * (cell_w + kGap), origin.y + static_cast<float>(row) * (cell_h + kGap));
        const ImVec2 p1(p0.x + cell_w, p0.y + cell_h);
        const ImVec2 img1(p1.x, p0.y + image_h);
        probe.rect("cells/" + std::to_string(slot), {p0.x, p0.y, cell_w, cell_h});
        probe.rect("cell_images/" + std::to_string(slot), {p0.x, p0.y, cell_w, image_h});

        // The live effect, rendered into its own texture at the cell's pixel size.
        const unsigned tex = stage.candidates.render(slot, static_cast<int>(cell_w), static_cast<int>(image_h),
                                                     view.prefs->background, view.style, stage.renderer);
        // The caption strip only: the picture covers the rest (a software renderer fills every layer).
        dl->AddRectFilled(ImVec2(p0.x, img1.y), p1, ImGui::GetColorU32(ImVec4(0.045f, 0.045f, 0.06f, 1.0f)), 6.0f,
                          ImDrawFlags_RoundCornersBottom);
        if (tex != 0) {
            dl->AddImageRounded(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), p0, img1, ImVec2(0, 1), ImVec2(1, 0),
                                IM_COL32_WHITE, 6.0f, ImDrawFlags_RoundCornersTop);
        }
        if (!stage.candidates[slot].error.empty()) {
            dl->AddText(ImVec2(p0.x + 10, p0.y + 10), col(kColourError), "cannot run this candidate");
        } else if (!stage.candidates[slot].gpu_error.empty()) {
            dl->AddText(ImVec2(p0.x + 10, p0.y + 10), col(kColourError), "on the processor: the graphics card cannot run it");
            if (hovered_window && mouse.x >= p0.x && mouse.x < p1.x && mouse.y >= p0.y && mouse.y < img1.y)
                ImGui::SetTooltip("%s", stage.candidates[slot].gpu_error.c_str());
        }

        // Caption in words: the look ("rising orange swirl"), then the function and spawn shape
        // (paper Fig. 4a); what the network sees is in the tooltip.
        const fx::Effect& e = session.candidate(slot).effect.get();
        const float tx = p0.x + 10.0f, ty = img1.y + 5.0f, room = cell_w - 20.0f;
        const std::string& look = stage.candidates[slot].look;
        ImGui::PushFont(bold_font());
        dl->AddText(ImVec2(tx, ty), col(kColourActivation), fit_text(look, room, text_width).c_str());
        ImGui::PopFont();
        probe.value("captions/" + std::to_string(slot), look);
        const std::string details = fit_text(spaced(neat::activation_name(e.genome.hidden_activation)) + ", " +
                                                 std::string(activation_look(e.genome.hidden_activation)) + "  |  " +
                                                 spaced(fx::shape_name(e.settings.shape)),
                                             room, text_width);
        dl->AddText(ImVec2(tx, ty + line + 2.0f), col(kColourCaption, 0.8f), details.c_str());
        if (hovered_window && mouse.x >= p0.x && mouse.x < p1.x && mouse.y >= img1.y && mouse.y < p1.y)
            ImGui::SetTooltip("%s", caption_details(session, look, slot).c_str());

        // Slot number, star, selection and hover.
        const std::string number = std::to_string(slot + 1);
        dl->AddText(ImVec2(p0.x + 8, p0.y + 6), col(ImVec4(1, 1, 1, 0.35f)), number.c_str());
        const auto sel = session.selection();
        const auto it = std::find(sel.begin(), sel.end(), slot);
        const bool hovered = hovered_window && mouse.x >= p0.x && mouse.x < p1.x && mouse.y >= p0.y && mouse.y < p1.y;
        const ImVec2 star_c(p1.x - kStarRadius - 8.0f, p0.y + kStarRadius + 7.0f);
        const ImVec2 star0(star_c.x - kStarRadius - 4, star_c.y - kStarRadius - 4), star1(star_c.x + kStarRadius + 4, star_c.y + kStarRadius + 4);
        const bool starred = session.favourite(session.current(), slot) != nullptr;
        probe.rect("star_buttons/" + std::to_string(slot), {star0.x, star0.y, star1.x - star0.x, star1.y - star0.y});
        const bool star_hot = hovered && mouse.x >= star0.x && mouse.x < star1.x && mouse.y >= star0.y && mouse.y < star1.y;
        if (hovered) this->hovered = slot;
        // Not this: a small button left of the star; a rejected cell is dimmed and crossed.
        const bool rejected = session.is_rejected(slot);
        const char* reject_label = rejected ? "Rejected" : "Not this";
        const ImVec2 rs = ImGui::CalcTextSize(reject_label);
        const ImVec2 rej1(star0.x - 6.0f, star1.y), rej0(rej1.x - rs.x - 12.0f, star0.y);
        probe.rect("reject_buttons/" + std::to_string(slot), {rej0.x, rej0.y, rej1.x - rej0.x, rej1.y - rej0.y});
        if (rejected) {
            dl->AddRectFilled(p0, img1, IM_COL32(0, 0, 0, 170), 6.0f, ImDrawFlags_RoundCornersTop);
            dl->AddLine(ImVec2(p0.x + 12, p0.y + 12), ImVec2(img1.x - 12, img1.y - 12), col(kColourError, 0.7f), 3.0f);
            dl->AddLine(ImVec2(img1.x - 12, p0.y + 12), ImVec2(p0.x + 12, img1.y - 12), col(kColourError, 0.7f), 3.0f);
        }
        const bool reject_hot = hovered && mouse.x >= rej0.x && mouse.x < rej1.x && mouse.y >= rej0.y && mouse.y < rej1.y;
        if (rejected || hovered) {
            dl->AddRectFilled(rej0, rej1, col(rejected ? kColourError : ImVec4(0, 0, 0, 0.6f), reject_hot ? 0.95f : 0.7f), 4.0f);
            dl->AddText(ImVec2(rej0.x + 6.0f, rej0.y + (rej1.y - rej0.y - rs.y) * 0.5f), IM_COL32(235, 235, 235, 255), reject_label);
            if (reject_hot)
                ImGui::SetTooltip(rejected ? "Rejected: never bred, evolution steers away from it. Click (or X) to take it back"
                                           : "Not this (X): never breed it, and steer away from it");
        }
        if (starred || hovered) {
            draw_star(dl, star_c, kStarRadius, starred ? col(kColourStar) : col(ImVec4(1, 1, 1, star_hot ? 0.9f : 0.45f)), starred);
            if (star_hot) ImGui::SetTooltip(starred ? "A favourite (Stars tab): click to remove the star" : "Mark as a favourite (F)");
        }
        if (it != sel.end()) {
            dl->AddRect(ImVec2(p0.x - 1, p0.y - 1), ImVec2(p1.x + 1, p1.y + 1), col(kColourAccent), 7.0f, 0, 3.0f);
            if (sel.size() > 1) {
                const std::string order = "parent " + std::to_string(it - sel.begin() + 1);
                const float w = ImGui::CalcTextSize(order.c_str()).x;
                const float right = p1.x - 2 * kStarRadius - 16.0f;
                dl->AddRectFilled(ImVec2(right - w - 12, p0.y + 6), ImVec2(right, p0.y + 8 + line), col(kColourAccent, 0.85f), 4.0f);
                dl->AddText(ImVec2(right - w - 6, p0.y + 7), IM_COL32(20, 20, 20, 255), order.c_str());
            }
        } else if (hovered) {
            dl->AddRect(p0, p1, col(ImVec4(1, 1, 1, 0.25f)), 6.0f, 0, 1.5f);
        }

        // Input: the callback queue, so a quick click or double click is never lost.
        if (hovered_window) {
            for (const Click& c : stage.clicks) {
                if (c.button != 0 || !inside(c, p0, p1)) continue;
                if (inside(c, star0, star1)) act.toggle_star(slot);
                else if (inside(c, rej0, rej1)) act.toggle_reject(slot);
                else if (c.double_click) act.zoom(slot);
                else act.select(slot, c.ctrl || c.shift);
            }
        }
    }
    draw_hint(session, view, probe, origin, avail);
    ImGui::Dummy(avail);
}

}  // namespace neatfx::app
