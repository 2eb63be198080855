/// The 3x3 grid of live candidates with captions (main_screen.h).
#include "app/main_screen.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include <imgui.h>

#include "app/app.h"
#include "app/style.h"

namespace neatfx::app {

namespace {

constexpr float kGap = 8.0f;

ImU32 col(const ImVec4& c, float alpha = 1.0f) { return ImGui::GetColorU32(ImVec4(c.x, c.y, c.z, c.w * alpha)); }

bool inside(const App::Click& c, ImVec2 a, ImVec2 b) { return c.x >= a.x && c.x < b.x && c.y >= a.y && c.y < b.y; }

}  // namespace

void MainScreen::Draw(App& app) {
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

    for (int slot = 0; slot < iec::kCandidates; ++slot) {
        const int row = slot / 3, column = slot % 3;
        const ImVec2 p0(origin.x + static_cast<float>(column) * (cell_w + kGap), origin.y + static_cast<float>(row) * (cell_h + kGap));
        const ImVec2 p1(p0.x + cell_w, p0.y + cell_h);
        const ImVec2 img1(p1.x, p0.y + image_h);
        app.cell_rects[slot] = {p0.x, p0.y, cell_w, cell_h};
        app.cell_image_rects[slot] = {p0.x, p0.y, cell_w, image_h};

        // The live effect, rendered into its own texture at the cell's pixel size.
        const unsigned tex = app.candidates.render(slot, static_cast<int>(cell_w), static_cast<int>(image_h), app.background,
                                                   app.style, *app.renderer);
        dl->AddRectFilled(p0, p1, ImGui::GetColorU32(ImVec4(0.045f, 0.045f, 0.06f, 1.0f)), 6.0f);
        if (tex != 0) {
            dl->AddImageRounded(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), p0, img1, ImVec2(0, 1), ImVec2(1, 0),
                                IM_COL32_WHITE, 6.0f, ImDrawFlags_RoundCornersTop);
        }
        const auto& view = app.candidates[slot];
        if (!view.error.empty()) {
            dl->AddText(ImVec2(p0.x + 10, p0.y + 10), col(kColourError), "cannot run this candidate");
        }

        // Caption (paper Fig. 4a): activation, generation shape, inputs; the network's size.
        const iec::Caption cap = app.session.caption(slot);
        const float tx = p0.x + 10.0f, ty = img1.y + 5.0f;
        ImGui::PushFont(bold_font());
        dl->AddText(ImVec2(tx, ty), col(kColourActivation), cap.activation.c_str());
        const float aw = ImGui::CalcTextSize(cap.activation.c_str()).x;
        ImGui::PopFont();
        const std::string shape = "  " + cap.shape;
        dl->AddText(ImVec2(tx + aw, ty), col(kColourCaption), shape.c_str());
        dl->AddText(ImVec2(tx, ty + line + 2.0f), col(kColourCaption, 0.85f), cap.inputs.c_str());
        const float sw = ImGui::CalcTextSize(cap.structure.c_str()).x;
        dl->AddText(ImVec2(p1.x - 10.0f - sw, ty + line + 2.0f), col(kColourCaption, 0.5f), cap.structure.c_str());

        // Slot number, selection and hover.
        const std::string number = std::to_string(slot + 1);
        dl->AddText(ImVec2(p0.x + 8, p0.y + 6), col(ImVec4(1, 1, 1, 0.35f)), number.c_str());
        const auto sel = app.session.selection();
        const auto it = std::find(sel.begin(), sel.end(), slot);
        const bool hovered = hovered_window && mouse.x >= p0.x && mouse.x < p1.x && mouse.y >= p0.y && mouse.y < p1.y;
        if (it != sel.end()) {
            dl->AddRect(ImVec2(p0.x - 1, p0.y - 1), ImVec2(p1.x + 1, p1.y + 1), col(kColourAccent), 7.0f, 0, 3.0f);
            if (sel.size() > 1) {
                const std::string order = "parent " + std::to_string(it - sel.begin() + 1);
                const float w = ImGui::CalcTextSize(order.c_str()).x;
                dl->AddRectFilled(ImVec2(p1.x - w - 18, p0.y + 6), ImVec2(p1.x - 6, p0.y + 8 + line), col(kColourAccent, 0.85f), 4.0f);
                dl->AddText(ImVec2(p1.x - w - 12, p0.y + 7), IM_COL32(20, 20, 20, 255), order.c_str());
            }
        } else if (hovered) {
            dl->AddRect(p0, p1, col(ImVec4(1, 1, 1, 0.25f)), 6.0f, 0, 1.5f);
        }

        // Input: the callback queue, so a quick click or double click is never lost.
        if (hovered_window) {
            for (const App::Click& c : app.clicks) {
                if (c.button != 0 || !inside(c, p0, p1)) continue;
                if (c.double_click) app.zoom(slot);
                else app.select(slot, c.ctrl || c.shift);
            }
        }
    }
    ImGui::Dummy(avail);
}

}  // namespace neatfx::app
