// The key and mouse help over the editor (help_overlay.h).
#include "app/help_overlay.h"

#include <imgui.h>

#include "app/style.h"

namespace neatfx::app {

void HelpOverlay::Draw(const View& view, Actions& act, Probe& probe) {
    if (!view.show_help) return;
    bool open = true;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(vp->WorkSize.x - 40.0f, vp->WorkSize.y - 40.0f));
    ImGui::SetNextWindowBgAlpha(0.96f);
    if (!ImGui::Begin("Keys and mouse", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                                          ImGuiWindowFlags_NoCollapse)) {
        ImGui::End();
        if (!open) act.set_help(false);
        return;
    }
    static const char* const rows[][2] = {
        {"click", "pick the candidate you like"},
        {"Ctrl-click or Shift-click", "pick several (or drop one), your favourite first: their offspring are crossed, and the order tells evolution what you like most"},
        {"X, or Not this in a cell", "reject the candidate under the mouse: it is never bred, and evolution steers away from it (again: take it back)"},
        {"N", "new generation: nine variations of what you picked"},
        {"M", "more like this: nine close variations of what you picked"},
        {"Shift+N", "surprise me: nine bold variations of what you picked"},
        {"L", "slider: nine steps from candidate 1 to the one you picked, from your first pick to your second, a "
              "3x3 plane of three picks, or with none picked toward where your picks point"},
        {"1, 2, 3", "offspring make a small, medium or large change"},
        {"T", "fine-tune on or off: small steps that still differ"},
        {"R", "reset: nine brand-new random candidates"},
        {"double-click, Z or Enter", "zoom into the picked candidate (its network beside it)"},
        {"Esc", "back to the nine; closes this help"},
        {"F, or the star in a cell", "mark the picked candidate as a favourite (Stars tab)"},
        {"Ctrl+Z", "undo: back to the generation before"},
        {"Ctrl+Y or Ctrl+Shift+Z", "redo"},
        {"Ctrl+S", "save the picked candidate as an effect file"},
        {"Ctrl+O", "open an effect file as the seed of a new generation"},
        {"Ctrl+E", "export the picked candidate: PNG, GIF or sprite sheet"},
        {"Ctrl+P", "publish the picked candidate to a gallery server (Gallery tab: its effects, to open as seeds)"},
        {"Space", "pause or play the animation"},
        {". (full stop)", "one frame forward while paused"},
        {"zoom view: drag / wheel", "turn the camera / move it closer or further"},
        {"zoom view: double-click", "back to the starting view"},
        {"a number: drag", "change it; one drag is one undo step"},
        {"a number: click or double-click", "type a new value; Enter applies it, Esc cancels"},
        {"History tab", "click a generation to go back to it"},
        {"Stars tab", "your favourites: name them, show them again"},
        {"a file name", "a name alone goes into the folder last used; an existing file is replaced only when you confirm"},
        {"F1 or ?", "this help"},
    };
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("does", ImGuiTableColumnFlags_WidthFixed, 430.0f);
        for (const auto& r : rows) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(kColourAccent, "%s", r[0]);
            ImGui::TableNextColumn();
            ImGui::TextWrapped("%s", r[1]);
        }
        ImGui::EndTable();
    }
    ImGui::Spacing();
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 640.0f);
    ImGui::TextDisabled("While you type in a field, keys type; no shortcut fires. Everything is saved after every action in %s.",
                        view.session_path.string().c_str());
    ImGui::PopTextWrapPos();
    const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
    probe.rect("help_window", {wp.x, wp.y, ws.x, ws.y});
    ImGui::End();
    if (!open) act.set_help(false);
}

}  // namespace neatfx::app
