/// Input callbacks and shortcuts (input.h).
#include "app/input.h"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "app/app.h"
#include "app/words.h"

namespace neatfx::app {

namespace {

/// Seconds two presses may be apart (and pixels) to make a double click.
constexpr double kDoubleClickTime = 0.45;
constexpr float kDoubleClickDistance = 8.0f;
/// Characters are held at most this long for a dialog that never took them.
constexpr double kMaxHoldSeconds = 10.0;  // a safety net: holds end in a few frames, also under load

App* of(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

}  // namespace

void AppCallbacks::install(GLFWwindow* window) {
    glfwSetCharCallback(window, &AppCallbacks::character);
    glfwSetKeyCallback(window, &AppCallbacks::key);
    // Mouse: ImGui's backend chains to the callback installed before it, so ours goes first.
}

/// ImGui 1.86 samples key state once per frame, so a press and release inside one frame
/// (xdotool, a fast typist, a slow frame) would be lost: presses are forwarded at once and the
/// release of a key pressed during the same frame is held back until after the next NewFrame.
/// Presses are also queued for the editor's shortcuts.
void AppCallbacks::key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    App* app = of(w);
    if (action == GLFW_PRESS || action == GLFW_REPEAT) app->key_queue_.push_back({key, mods});
    // Ctrl+S, O or E open a dialog at the end of this frame: what is typed after them in the same
    // batch of events is for its path field, so holding starts now, not when the dialog opens.
    if (action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) != 0 && !app->keyboard_taken() &&
        (key == GLFW_KEY_S || key == GLFW_KEY_O || key == GLFW_KEY_E)) {
        app->hold_typing();
        app->hold_for_shortcut_ = true;  // the shortcut itself still fires (keyboard_taken)
        ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
        app->pressed_this_frame_.push_back(key);
        return;
    }
    if (app->holding_typing_) {  // for the field about to take the keyboard, after its characters
        app->held_.push_back({key, scancode, action, mods, 0});
        return;
    }
    if (action == GLFW_PRESS) app->pressed_this_frame_.push_back(key);
    if (action == GLFW_RELEASE &&
        std::find(app->pressed_this_frame_.begin(), app->pressed_this_frame_.end(), key) != app->pressed_this_frame_.end()) {
        app->deferred_releases_.push_back({key, scancode, mods});
        return;
    }
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
}

void AppCallbacks::character(GLFWwindow* w, unsigned c) {
    App* app = of(w);
    app->char_queue_.push_back(c);
    if (app->holding_typing_) app->held_.push_back({-1, 0, 0, 0, c});
    else ImGui_ImplGlfw_CharCallback(w, c);
}

void AppCallbacks::mouse(GLFWwindow* w, int button, int action, int mods) {
    if (action != GLFW_PRESS) return;
    App* app = of(w);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    App::Click c;
    c.x = static_cast<float>(x);
    c.y = static_cast<float>(y);
    c.button = button;
    c.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    c.shift = (mods & GLFW_MOD_SHIFT) != 0;
    const double now = glfwGetTime();
    // Presses are timed when their events are read, once a frame: a slow frame between two
    // presses of a double click adds its length to the allowance, so load never splits one.
    const double slack = std::max(0.0, app->poll_time_ - app->prev_poll_time_);
    c.double_click = button == 0 && now - app->last_press_time_ < kDoubleClickTime + slack &&
                     std::abs(c.x - app->last_press_x_) < kDoubleClickDistance &&
                     std::abs(c.y - app->last_press_y_) < kDoubleClickDistance;
    if (button == 0) {
        // A third press starts a new pair.
        app->last_press_time_ = c.double_click ? -1.0 : now;
        app->last_press_x_ = c.x;
        app->last_press_y_ = c.y;
    }
    app->click_queue_.push_back(c);
}

void AppCallbacks::flush(App& app) {
    auto releases = std::move(app.deferred_releases_);
    app.deferred_releases_.clear();
    app.pressed_this_frame_.clear();
    for (const auto& r : releases) ImGui_ImplGlfw_KeyCallback(app.window_, r[0], r[1], GLFW_RELEASE, r[2]);
    if (app.holding_typing_ && glfwGetTime() - app.holding_since_ > kMaxHoldSeconds) app.drop_typing();
}

void AppCallbacks::deliver_held(App& app) {
    if (!app.flush_held_) return;
    app.flush_held_ = false;
    ImGuiIO& io = ImGui::GetIO();
    // In the order typed; a release of a key pressed here waits for the next frame (as in key()).
    for (const App::HeldInput& h : app.held_) {
        if (h.key < 0) {
            io.AddInputCharacter(h.c);
            continue;
        }
        if (h.action == GLFW_PRESS) app.pressed_this_frame_.push_back(h.key);
        if (h.action == GLFW_RELEASE && std::find(app.pressed_this_frame_.begin(), app.pressed_this_frame_.end(), h.key) !=
                                            app.pressed_this_frame_.end()) {
            app.deferred_releases_.push_back({h.key, h.scancode, h.mods});
            continue;
        }
        ImGui_ImplGlfw_KeyCallback(app.window_, h.key, h.scancode, h.action, h.mods);
    }
    app.held_.clear();
    app.holding_typing_ = false;
}

// --- App's keyboard ---------------------------------------------------------------------------

void App::hold_typing() {
    if (!holding_typing_) {
        held_.clear();
        holding_since_ = glfwGetTime();
    }
    holding_typing_ = true;
    flush_held_ = false;  // a field is (again) about to take the keyboard: keep holding
}

void App::release_typing() {
    // Still held until deliver_held hands everything over, so what arrives meanwhile keeps its place.
    if (holding_typing_) flush_held_ = true;
}

void App::drop_typing() {
    holding_typing_ = false;
    flush_held_ = false;
    held_.clear();
}

bool App::keyboard_taken() const {
    return ImGui::GetIO().WantTextInput || (holding_typing_ && !hold_for_shortcut_) || typing.pending() || toolbar.text_pending ||
           ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
}

void App::handle_keys() {
    auto keys = std::move(key_queue_);
    auto chars = std::move(char_queue_);
    key_queue_.clear();
    char_queue_.clear();
    for (unsigned c : chars) {
        if (c == '?' && !keyboard_taken()) show_help = !show_help;
    }
    for (auto [key, mods] : keys) {
        if (key == GLFW_KEY_F12) {
            capture_requested_ = true;
            continue;
        }
        if (key == GLFW_KEY_F1) {
            show_help = !show_help;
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
            else if (key == GLFW_KEY_S) toolbar.RequestSave(*this);
            else if (key == GLFW_KEY_O) toolbar.RequestOpen(*this);
            else if (key == GLFW_KEY_E) toolbar.RequestExport(*this);
            continue;
        }
        switch (key) {
            case GLFW_KEY_N: new_generation(shift ? iec::Steer::SurpriseMe : iec::Steer::AsSet); break;
            case GLFW_KEY_M: new_generation(iec::Steer::MoreLikeThis); break;
            case GLFW_KEY_1: set_change(kSmallChange); break;
            case GLFW_KEY_2: set_change(kMediumChange); break;
            case GLFW_KEY_3: set_change(kLargeChange); break;
            case GLFW_KEY_T: set_refine(!session.evolution().refine); break;
            case GLFW_KEY_R: reset(); break;
            case GLFW_KEY_F: toggle_star(); break;
            case GLFW_KEY_Z:
            case GLFW_KEY_ENTER:
            case GLFW_KEY_KP_ENTER:
                if (mode == Mode::Grid) zoom(target_slot() < 0 ? 0 : target_slot());
                break;
            case GLFW_KEY_ESCAPE:
                if (show_help) show_help = false;
                else unzoom();
                break;
            case GLFW_KEY_SPACE: paused = !paused; break;
            case GLFW_KEY_PERIOD: step_once = true; break;
            default: break;
        }
    }
}

}  // namespace neatfx::app
