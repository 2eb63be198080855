/// The dark theme and fonts (style.h).
#include "app/style.h"

#include <cmath>
#include <filesystem>

namespace neatfx::app {

namespace {

ImFont* g_bold = nullptr;

const char* find_font(const char* const* candidates) {
    std::error_code ec;
    for (const char* const* p = candidates; *p != nullptr; ++p) {
        if (std::filesystem::exists(*p, ec)) return *p;
    }
    return nullptr;
}

}  // namespace

void draw_star(ImDrawList* dl, ImVec2 c, float r, ImU32 colour, bool filled) {
    ImVec2 p[10];
    for (int i = 0; i < 10; ++i) {
        const float a = -1.5707963f + static_cast<float>(i) * 0.6283185f;
        const float k = i % 2 == 0 ? r : r * 0.42f;
        p[i] = ImVec2(c.x + k * std::cos(a), c.y + k * std::sin(a));
    }
    if (filled) {
        // Star-shaped around its centre: a fan of triangles fills it (it is not convex).
        for (int i = 0; i < 10; ++i) dl->AddTriangleFilled(c, p[i], p[(i + 1) % 10], colour);
    } else {
        dl->AddPolyline(p, 10, colour, ImDrawFlags_Closed, 1.5f);
    }
}

ImFont* bold_font() { return g_bold != nullptr ? g_bold : ImGui::GetFont(); }

void apply_style() {
    ImGuiIO& io = ImGui::GetIO();
    static const char* const regular[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", nullptr};
    static const char* const bold[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", nullptr};
    if (const char* f = find_font(regular)) {
        io.Fonts->AddFontFromFileTTF(f, 15.0f);
        if (const char* b = find_font(bold)) g_bold = io.Fonts->AddFontFromFileTTF(b, 15.0f);
    } else {
        io.Fonts->AddFontDefault();
    }

    ImGui::StyleColorsDark();
    ImGuiStyle& s = ImGui::GetStyle();
    s.WindowRounding = 6.0f;
    s.ChildRounding = 6.0f;
    s.FrameRounding = 4.0f;
    s.GrabRounding = 4.0f;
    s.PopupRounding = 6.0f;
    s.TabRounding = 4.0f;
    s.FramePadding = ImVec2(8, 4);
    s.ItemSpacing = ImVec2(8, 6);
    s.WindowPadding = ImVec2(10, 10);
    ImVec4* c = s.Colors;
    c[ImGuiCol_WindowBg] = ImVec4(0.07f, 0.07f, 0.09f, 1.0f);
    c[ImGuiCol_ChildBg] = ImVec4(0.09f, 0.09f, 0.11f, 1.0f);
    c[ImGuiCol_PopupBg] = ImVec4(0.10f, 0.10f, 0.13f, 0.98f);
    c[ImGuiCol_FrameBg] = ImVec4(0.16f, 0.17f, 0.21f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.24f, 0.30f, 1.0f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.26f, 0.28f, 0.36f, 1.0f);
    c[ImGuiCol_Button] = ImVec4(0.18f, 0.20f, 0.26f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.28f, 0.33f, 0.45f, 1.0f);
    c[ImGuiCol_ButtonActive] = ImVec4(0.35f, 0.42f, 0.60f, 1.0f);
    c[ImGuiCol_Header] = ImVec4(0.22f, 0.26f, 0.36f, 1.0f);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.33f, 0.45f, 1.0f);
    c[ImGuiCol_HeaderActive] = ImVec4(0.35f, 0.42f, 0.60f, 1.0f);
    c[ImGuiCol_Tab] = ImVec4(0.14f, 0.15f, 0.19f, 1.0f);
    c[ImGuiCol_TabHovered] = ImVec4(0.28f, 0.33f, 0.45f, 1.0f);
    c[ImGuiCol_TabActive] = ImVec4(0.24f, 0.28f, 0.39f, 1.0f);
    c[ImGuiCol_SliderGrab] = ImVec4(0.95f, 0.65f, 0.25f, 1.0f);
    c[ImGuiCol_SliderGrabActive] = ImVec4(1.0f, 0.75f, 0.35f, 1.0f);
    c[ImGuiCol_CheckMark] = ImVec4(1.0f, 0.72f, 0.25f, 1.0f);
    c[ImGuiCol_PlotHistogram] = ImVec4(1.0f, 0.65f, 0.2f, 1.0f);
    c[ImGuiCol_Separator] = ImVec4(0.22f, 0.23f, 0.28f, 1.0f);
}

Rect last_item_rect() {
    const ImVec2 lo = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
    return {lo.x, lo.y, size.x, size.y};
}

}  // namespace neatfx::app
