// The editor's keyboard shortcuts (README, "The editor"; the help overlay lists them): keys read
// from the input queue at the end of each frame, none while a field or dialog has the keyboard.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/app.h"
#include "app/words.h"

namespace neatfx::app {

bool App::keyboard_taken() const {
    return ImGui::GetIO().WantTextInput || input_.holding() || settings_panel_.typing.pending() ||
           dialogs_.text_pending || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
}

void App::handle_keys() {
    for (unsigned c : input_.take_chars()) {
        if (c == '?' && !keyboard_taken()) show_help_ = !show_help_;
    }
    for (auto [key, mods] : input_.take_keys()) {
        if (key == GLFW_KEY_F12) {
            capture_requested_ = true;
            continue;
        }
        if (key == GLFW_KEY_F1) {
            show_help_ = !show_help_;
            continue;
        }
        // Typing in a field, a dialog open or opening (a shortcut earlier in this batch may
        // have asked for one): the keys are the field's, never shortcuts.
        if (keyboard_taken()) continue;
        const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
        const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
        if (ctrl) {
            if (key == GLFW_KEY_Z && !shift) undo();
            else if (key == GLFW_KEY_Y || (key == GLFW_KEY_Z && shift)) redo();
            else if (key == GLFW_KEY_S) dialogs_.RequestSave(session_, view(), *this);
            else if (key == GLFW_KEY_O) dialogs_.RequestOpen(view());
            else if (key == GLFW_KEY_E) dialogs_.RequestExport(session_, view(), *this);
            else if (key == GLFW_KEY_P) dialogs_.publish.Request(session_, view(), *this);
            continue;
        }
        switch (key) {
            case GLFW_KEY_N: new_generation(shift ? iec::Steer::SurpriseMe : iec::Steer::AsSet); break;
            case GLFW_KEY_M: new_generation(iec::Steer::MoreLikeThis); break;
            case GLFW_KEY_L: slider(); break;
            case GLFW_KEY_1: set_change(kSmallChange); break;
            case GLFW_KEY_2: set_change(kMediumChange); break;
            case GLFW_KEY_3: set_change(kLargeChange); break;
            case GLFW_KEY_T: set_refine(!session_.evolution().refine); break;
            case GLFW_KEY_R: reset(); break;
            case GLFW_KEY_F: toggle_star(-1); break;
            case GLFW_KEY_X: toggle_reject(-1); break;
            case GLFW_KEY_Z:
            case GLFW_KEY_ENTER:
            case GLFW_KEY_KP_ENTER:
                if (mode_ == Mode::Grid) zoom(target_slot() < 0 ? 0 : target_slot());
                break;
            case GLFW_KEY_ESCAPE:
                if (show_help_) show_help_ = false;
                else unzoom();
                break;
            case GLFW_KEY_SPACE: paused_ = !paused_; break;
            case GLFW_KEY_PERIOD: step_once_ = true; break;
            default: break;
        }
    }
}

}  // namespace neatfx::app
