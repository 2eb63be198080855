// The editor's GLFW input callbacks around ImGui's backend (key presses never lost inside one
// frame, mouse presses queued with their times for double clicks, typed characters held back
// while a dialog opens) and the shortcuts. Internal to app/.
#pragma once

struct GLFWwindow;

namespace neatfx::app {

class App;

struct AppCallbacks {
    /// Installs the callbacks (after ImGui_ImplGlfw_InitForOpenGL; ours forward to ImGui's).
    static void install(GLFWwindow* window);
    static void key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void character(GLFWwindow* w, unsigned c);
    static void mouse(GLFWwindow* w, int button, int action, int mods);
    /// Delivers held-back key releases, and held characters once released (call before
    /// glfwPollEvents, after the frame).
    static void flush(App& app);
    /// Hands characters released by release_typing to ImGui (call before ImGui::NewFrame).
    static void deliver_held(App& app);
};

}  // namespace neatfx::app
