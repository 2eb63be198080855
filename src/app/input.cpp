// The editor's input queue (input.h).
#include "app/input.h"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

namespace neatfx::app {

namespace {

/// Seconds two presses may be apart (and pixels) to make a double click.
constexpr double kDoubleClickTime = 0.45;
constexpr float kDoubleClickDistance = 8.0f;
/// Characters are held at most this long for a dialog that never took them.
constexpr double kMaxHoldSeconds = 10.0;  // a safety net: holds end in a few frames, also under load

InputQueue* of(GLFWwindow* w) { return static_cast<InputQueue*>(glfwGetWindowUserPointer(w)); }

}  // namespace

void InputQueue::install_mouse(GLFWwindow* window) {
    window_ = window;
    glfwSetWindowUserPointer(window, this);
    glfwSetMouseButtonCallback(window, &InputQueue::mouse);
}

void InputQueue::install_keys(std::function<bool()> keyboard_taken) {
    keyboard_taken_ = std::move(keyboard_taken);
    glfwSetCharCallback(window_, &InputQueue::character);
    glfwSetKeyCallback(window_, &InputQueue::key);
}

/// ImGui 1.86 samples key state once per frame, so a press and release inside one frame
/// (xdotool, a fast typist, a slow frame) would be lost: presses are forwarded at once and the
/// release of a key pressed during the same frame is held back until after the next NewFrame.
/// Presses are also queued for the editor's shortcuts.
void InputQueue::key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    InputQueue* q = of(w);
    if (action == GLFW_PRESS || action == GLFW_REPEAT) q->keys_.push_back({key, mods});
    // Ctrl+S, O or E open a dialog at the end of this frame: what is typed after them in the same
    // batch of events is for its path field, so holding starts now, not when the dialog opens.
    if (action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) != 0 && !q->keyboard_taken_() &&
        (key == GLFW_KEY_S || key == GLFW_KEY_O || key == GLFW_KEY_E)) {
        q->hold(true);  // the shortcut itself still fires (holding() stays false)
        ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
        q->pressed_this_frame_.push_back(key);
        return;
    }
    if (q->holding_) {  // for the field about to take the keyboard, after its characters
        q->held_.push_back({key, scancode, action, mods, 0});
        return;
    }
    if (action == GLFW_PRESS) q->pressed_this_frame_.push_back(key);
    if (action == GLFW_RELEASE &&
        std::find(q->pressed_this_frame_.begin(), q->pressed_this_frame_.end(), key) != q->pressed_this_frame_.end()) {
        q->deferred_releases_.push_back({key, scancode, mods});
        return;
    }
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
}

void InputQueue::character(GLFWwindow* w, unsigned c) {
    InputQueue* q = of(w);
    q->chars_.push_back(c);
    if (q->holding_) q->held_.push_back({-1, 0, 0, 0, c});
    else ImGui_ImplGlfw_CharCallback(w, c);
}

void InputQueue::mouse(GLFWwindow* w, int button, int action, int mods) {
    if (action != GLFW_PRESS) return;
    InputQueue* q = of(w);
    // ImGui 1.86 gives the characters of a click's frame to the field active before it, so what
    // is typed after a press waits for the next frame: for the field the click makes active.
    q->hold(true);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    Click c;
    c.x = static_cast<float>(x);
    c.y = static_cast<float>(y);
    c.button = button;
    c.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    c.shift = (mods & GLFW_MOD_SHIFT) != 0;
    const double now = glfwGetTime();
    // Presses are timed when their events are read, once a frame: a slow frame between two
    // presses of a double click adds its length to the allowance, so load never splits one.
    const double slack = std::max(0.0, q->poll_time_ - q->prev_poll_time_);
    c.double_click = button == 0 && now - q->last_press_time_ < kDoubleClickTime + slack &&
                     std::abs(c.x - q->last_press_x_) < kDoubleClickDistance &&
                     std::abs(c.y - q->last_press_y_) < kDoubleClickDistance;
    if (button == 0) {
        // A third press starts a new pair.
        q->last_press_time_ = c.double_click ? -1.0 : now;
        q->last_press_x_ = c.x;
        q->last_press_y_ = c.y;
    }
    q->queued_clicks_.push_back(c);
}

void InputQueue::poll() {
    auto releases = std::move(deferred_releases_);
    deferred_releases_.clear();
    pressed_this_frame_.clear();
    for (const auto& r : releases) ImGui_ImplGlfw_KeyCallback(window_, r[0], r[1], GLFW_RELEASE, r[2]);
    if (holding_ && glfwGetTime() - holding_since_ > kMaxHoldSeconds) drop_held();
    prev_poll_time_ = poll_time_;
    poll_time_ = glfwGetTime();
    glfwPollEvents();
    clicks_.swap(queued_clicks_);
    queued_clicks_.clear();
}

void InputQueue::deliver_held() {
    if (!flush_held_) return;
    flush_held_ = false;
    ImGuiIO& io = ImGui::GetIO();
    // In the order typed; a release of a key pressed here waits for the next frame (as in key()).
    for (const Held& h : held_) {
        if (h.key < 0) {
            io.AddInputCharacter(h.c);
            continue;
        }
        if (h.action == GLFW_PRESS) pressed_this_frame_.push_back(h.key);
        if (h.action == GLFW_RELEASE &&
            std::find(pressed_this_frame_.begin(), pressed_this_frame_.end(), h.key) != pressed_this_frame_.end()) {
            deferred_releases_.push_back({h.key, h.scancode, h.mods});
            continue;
        }
        ImGui_ImplGlfw_KeyCallback(window_, h.key, h.scancode, h.action, h.mods);
    }
    held_.clear();
    holding_ = hold_is_brief_ = false;
}

void InputQueue::end_frame(bool field_pending) {
    if (field_pending) hold(false);
    else if (holding_) flush_held_ = true;  // still held until deliver_held hands everything over
}

void InputQueue::hold(bool brief) {
    if (!holding_) {
        held_.clear();
        holding_since_ = glfwGetTime();
        hold_is_brief_ = brief;
    }
    if (!brief) hold_is_brief_ = false;
    holding_ = true;
    flush_held_ = false;  // a field is (again) about to take the keyboard: keep holding
}

void InputQueue::drop_held() {
    holding_ = hold_is_brief_ = false;
    flush_held_ = false;
    held_.clear();
}

std::vector<std::pair<int, int>> InputQueue::take_keys() { return std::exchange(keys_, {}); }
std::vector<unsigned> InputQueue::take_chars() { return std::exchange(chars_, {}); }

}  // namespace neatfx::app
