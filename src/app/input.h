// The editor's input queue around ImGui's GLFW backend: key presses never lost inside one frame,
// mouse presses queued with their times for double clicks, and what is typed while a field is
// about to take the keyboard (a dialog opening, a click in a field) held back and delivered to
// it in order. Panels read this frame's clicks; App reads the keys and characters for its
// shortcuts.
#pragma once

#include <array>
#include <functional>
#include <utility>
#include <vector>

struct GLFWwindow;

namespace neatfx::app {

/// A mouse press on the window this frame.
struct Click {
    float x = 0, y = 0;  ///< window pixels (ImGui coordinates)
    int button = 0;
    bool ctrl = false, shift = false;
    bool double_click = false;
};

class InputQueue {
public:
    /// Installs the callbacks: the mouse one before ImGui_ImplGlfw_InitForOpenGL (ImGui's backend
    /// chains to it), then install_keys after it (ours forward to ImGui's). `keyboard_taken`
    /// says whether a field, a dialog or one about to open has the keyboard.
    void install_mouse(GLFWwindow* window);
    void install_keys(std::function<bool()> keyboard_taken);
    /// The frame's events: releases held back from the last frame go to ImGui, then
    /// glfwPollEvents; clicks() are this frame's presses after it.
    void poll();
    /// Hands characters released at the end of the last frame to ImGui (call before NewFrame).
    void deliver_held();
    /// After the frame's UI: while `field_pending` (a field is about to take the keyboard), what
    /// is typed is held back for it; once it has the keyboard, released in order.
    void end_frame(bool field_pending);
    /// Typed characters are being held for a field (shortcuts are off meanwhile).
    bool holding() const { return holding_ && !hold_is_brief_; }
    /// This frame's presses; a panel that handles one clears them.
    std::vector<Click>& clicks() { return clicks_; }
    /// Key presses (GLFW key, mods) and typed characters since the last call.
    std::vector<std::pair<int, int>> take_keys();
    std::vector<unsigned> take_chars();

private:
    static void key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void character(GLFWwindow* w, unsigned c);
    static void mouse(GLFWwindow* w, int button, int action, int mods);
    /// Holds what is typed from now on; `brief`: only until the next frame, shortcuts on.
    void hold(bool brief);
    void drop_held();

    GLFWwindow* window_ = nullptr;
    std::function<bool()> keyboard_taken_;
    std::vector<std::pair<int, int>> keys_;
    std::vector<unsigned> chars_;
    /// Typed while a field was about to take the keyboard, in order: a character (key < 0, `c`)
    /// or a key event (GLFW key, scancode, action, mods).
    struct Held {
        int key = -1, scancode = 0, action = 0, mods = 0;
        unsigned c = 0;
    };
    std::vector<Held> held_;
    bool holding_ = false, flush_held_ = false;
    /// Held only until the next frame, since a Ctrl+S/O/E press or a mouse press among the
    /// frame's events: shortcuts still fire (holding() is false).
    bool hold_is_brief_ = false;
    double holding_since_ = 0.0;
    std::vector<Click> queued_clicks_, clicks_;
    std::vector<int> pressed_this_frame_;               ///< keys pressed since the last NewFrame
    std::vector<std::array<int, 3>> deferred_releases_;  ///< key, scancode, mods
    double last_press_time_ = -1.0;
    /// When this and the previous glfwPollEvents began: a press's time is known only to within
    /// the frame between them, which a double click's allowance adds.
    double poll_time_ = 0.0, prev_poll_time_ = 0.0;
    float last_press_x_ = -1e9f, last_press_y_ = -1e9f;
};

}  // namespace neatfx::app
