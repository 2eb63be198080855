// The editor (paper §III-E, Fig. 4): a GLFW window with Dear ImGui over an iec::Session and the
// renderer. App owns every piece of state and the panels redraw from it each frame; actions
// autosave at the end of the frame. The test hooks (--test-capture, --frames) are in README.md.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/candidates.h"
#include "app/favourites_panel.h"
#include "app/history_panel.h"
#include "app/frame_rate.h"
#include "app/main_screen.h"
#include "app/number_field.h"
#include "app/preferences.h"
#include "app/settings_panel.h"
#include "app/toolbar.h"
#include "app/zoom_view.h"
#include "export/background.h"
#include "iec/autosave.h"
#include "iec/session.h"
#include "iec/session_file.h"
#include "net/thread_pool.h"
#include "render/renderer.h"

struct GLFWwindow;

namespace neatfx::app {

struct AppOptions {
    std::filesystem::path session;      ///< session file; empty = default_session_path()
    std::filesystem::path test_capture;  ///< --test-capture DIR; empty = off
    int frames = 0;                      ///< --frames N: quit after N frames; 0 = never
    std::optional<uint64_t> seed;        ///< seed of a new session; default from the OS
    fx::EffectClass cls = fx::EffectClass::Generic;  ///< --class: a new session's class
    int width = 1280, height = 800;      ///< initial window size, pixels
    int bench_frames = 0;                ///< --bench-frames N: time N frames, print, quit
    bool bench_json = false;             ///< --json: the bench report as JSON
    int quality = -1;                    ///< --quality LEVEL: drawn at that level (frame_rate.h); -1 adapts
};

/// $XDG_DATA_HOME/neatfx/session.json, else ~/.local/share/neatfx/session.json, else
/// ./neatfx-session.json.
std::filesystem::path default_session_path();
/// The folder Save/Open/Export default to: $XDG_DATA_HOME/neatfx/effects (as above).
std::filesystem::path default_effects_dir();

/// Where panels were drawn this frame, window pixels (for --test-capture's state.json).
struct Rect {
    float x = 0, y = 0, w = 0, h = 0;
};

/// The last ImGui item's rectangle, window pixels (for --test-capture's state.json).
Rect last_item_rect();

/// True when $DISPLAY or $WAYLAND_DISPLAY is set and GLFW can initialise (it is terminated again).
bool display_available();

/// Opens the editor window and runs it until closed; the exit code (0, or 1 when no window or
/// GL 3.3 context could be made, with the reason on stderr).
int run_editor(const AppOptions& options);

enum class Mode { Grid, Zoom };

/// A transient line in the status bar.
struct StatusMessage {
    std::string text;
    bool error = false;
    double until = 0.0;  ///< glfwGetTime() after which it fades
};



class App {
public:
    explicit App(AppOptions options);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    /// Window, GL, ImGui, session; false with *error when something cannot start.
    bool start(std::string* error);
    /// The main loop; returns the exit code.
    int run();

    // --- actions (each reports through the status bar; the session autosaves) -------------
    void select(int slot, bool additive);
    /// Nine offspring of the selection; `steer` as Session::new_generation (More like this,
    /// Surprise me).
    void new_generation(iec::Steer steer = iec::Steer::AsSet);
    /// The strength control's step (words.h: small, medium, large), for later generations.
    void set_change(double strength);
    /// Refine (fine-tune) on or off, for later generations.
    void set_refine(bool on);
    void reset();
    /// A reset in another class (the Effect tab's class, the Reset menu); one undo step.
    void reset_as(fx::EffectClass cls);
    void undo();
    void redo();
    void go_to(int generation);
    void zoom(int slot);
    /// The zoom view's "reset view" pose for the zoomed candidate: its own framing for a view
    /// of aspect `aspect` (width / height), so the effect fills the view (cached).
    render::OrbitCamera zoom_home(float aspect);
    void unzoom();
    void restart_all();
    /// Stars candidate `slot` of the generation on screen, or removes its star (-1: the
    /// target slot); favourites are listed in the Stars tab.
    void toggle_star(int slot = -1);
    /// Where Save, Open and Export start: the folder last used (preferences), else
    /// default_effects_dir(). Typed relative paths are inside it (files.cpp).
    std::filesystem::path effects_folder() const;
    void save_effect(const std::filesystem::path& path, const std::string& name);
    void open_effect(const std::filesystem::path& path);
    /// Shows `result` (an iec action's "" or message) as an error, or `ok` when it is empty.
    void report(const std::string& result, const std::string& ok = "");
    void info(const std::string& text);
    void error(const std::string& text);
    /// The slot Save/Export act on: the zoomed one in zoom mode, else the first selected; -1.
    int target_slot() const;
    /// Starts exporting candidate `slot` in the background (one export at a time; the folder is
    /// created); progress and Cancel show in the status bar, the outcome as a status message.
    void start_export(int slot, exports::Request request);
    /// Asks the running export to stop (it writes nothing).
    void cancel_export();

    /// True while the keyboard belongs to a text field, a dialog, or one about to open: no
    /// shortcut fires then.
    bool keyboard_taken() const;
    /// Typed characters are held back from ImGui (a dialog is opening and its field has no
    /// focus yet) until release_typing(); nothing typed fast is lost or taken for a shortcut.
    void hold_typing();
    /// The held characters go to the focused field at the start of the next frame.
    void release_typing();
    /// Drops held characters (the dialog closed before its field took them).
    void drop_typing();
    /// The number field being typed into (number_field.h).
    NumberTyping typing;

    /// A mouse press on the window this frame (GLFW callback queue: presses shorter than a
    /// frame are never lost, and a double click is detected by press times, not frames).
    struct Click {
        float x = 0, y = 0;  ///< window pixels (ImGui coordinates)
        int button = 0;
        bool ctrl = false, shift = false;
        bool double_click = false;
    };
    std::vector<Click> clicks;  ///< this frame's; a panel that handles one clears it

    // --- state (read and written by the panels) --------------------------------------------
    AppOptions options;
    std::filesystem::path session_path;
    iec::Session session;
    net::ThreadPool pool;
    Candidates candidates{pool};
    std::optional<render::Renderer> renderer;

    Mode mode = Mode::Grid;
    int zoom_slot = 0;
    render::OrbitCamera zoom_camera;  ///< the zoom view's own camera (starts at zoom_home)
    bool zoom_reframe = true;         ///< the zoom view sets zoom_camera to zoom_home on its next frame
    GlTarget zoom_target;

    bool paused = false;
    bool step_once = false;
    float playback_speed = 1.0f;
    Preferences prefs;             ///< view options, hint, folders (preferences.h); saved on change
    std::filesystem::path prefs_path;
    FrameRate frame_rate;          ///< frame times and the quality level they chose
    /// How candidates are drawn now: the view preferences and the quality level.
    render::RenderStyle view_style() const;
    bool show_help = false;
    std::string side_tab;  ///< the side panel's open tab this frame ("Effect", ...)
    StatusMessage status;
    double fps = 0.0;
    uint64_t frame = 0;

    Rect cell_rects[iec::kCandidates];  ///< the grid's cells this frame (image and caption)
    Rect cell_image_rects[iec::kCandidates];  ///< the live effect part of each cell
    Rect star_rects[iec::kCandidates];  ///< each cell's star (click: favourite)
    Rect hint_rect;                     ///< the first-run hint, when shown
    Rect help_rect;                     ///< the key help window, when shown
    Rect effect_rect, graph_rect;       ///< the zoom view's effect and network this frame
    std::map<std::string, Rect> field_rects;  ///< settings fields drawn this frame, by schema key
    std::map<std::string, Rect> tab_rects;    ///< the side panel's tabs, by name

    Toolbar toolbar;
    MainScreen main_screen;
    ZoomView zoom_view;
    SettingsPanel settings_panel;
    HistoryPanel history_panel;
    FavouritesPanel favourites_panel;
    HelpOverlay help_overlay;
    /// The running export (on its own thread and EGL context), if any.
    std::unique_ptr<exports::BackgroundExport> export_job;
    Rect export_cancel_rect;  ///< the status bar's Cancel button this frame (while exporting)
    /// The Export dialog this frame (for --test-capture): drawn or not, its GIF choice and its
    /// Export button.
    struct ExportDialogRects {
        bool open = false;
        bool replace = false;  ///< the path exists and Export asks to replace it
        Rect gif, go;
    } export_dialog;
    /// The last finished export, for --test-capture's state.json.
    struct ExportRecord {
        int count = 0;             ///< exports finished this run
        std::string outcome;       ///< "written", "cancelled" or "failed"
        std::string path;          ///< its output file
        uint64_t frames_during = 0;  ///< window frames drawn while it ran
    } last_export;

private:
    void frame_ui();
    /// Renders this frame's ImGui draw data over the window's cleared framebuffer (no swap).
    void draw_imgui_frame();
    void handle_keys();
    /// Writes the preferences file when they changed and no control is being dragged.
    void save_prefs_if_changed();
    /// Prints the --bench-frames report.
    void print_bench() const;
    /// Queues the session for the background writer when it changed (or the last write failed,
    /// every two seconds; at exit at once).
    void autosave(bool at_exit = false);
    void load_or_create_session();
    void write_test_state();
    void capture(const std::string& name);
    void set_title();
    void sync_candidates();
    /// Reports a finished export and drops it (each frame).
    void poll_export();
    friend struct AppCallbacks;

    GLFWwindow* window_ = nullptr;
    bool imgui_ready_ = false;
    uint64_t synced_revision_ = ~uint64_t{0};
    int synced_current_ = -1;
    double last_save_failure_ = -1e9;
    iec::SessionTextCache save_cache_;  ///< autosave re-serializes only what changed
    iec::AutosaveWriter save_writer_;   ///< and writes on a worker thread
    bool save_retry_ = false;           ///< the last queued write failed
    int capture_count_ = 0;
    std::string last_state_;
    std::string title_;
    /// Key presses (GLFW key, mods) and typed characters since the last frame.
    std::vector<std::pair<int, int>> key_queue_;
    std::vector<unsigned> char_queue_;
    /// Typed while a field was about to take the keyboard (hold_typing), in order: a character
    /// (key < 0, `c`) or a key event (GLFW key, scancode, action, mods).
    struct HeldInput {
        int key = -1, scancode = 0, action = 0, mods = 0;
        unsigned c = 0;
    };
    std::vector<HeldInput> held_;
    bool holding_typing_ = false, flush_held_ = false;
    bool hold_for_shortcut_ = false;  ///< held since a Ctrl+S/O/E press of this frame's events
    double holding_since_ = 0.0;
    Preferences saved_prefs_;
    std::vector<Click> click_queue_;
    std::vector<int> pressed_this_frame_;               ///< keys pressed since the last NewFrame
    std::vector<std::array<int, 3>> deferred_releases_;  ///< key, scancode, mods
    double last_press_time_ = -1.0;
    /// When this and the previous glfwPollEvents began: a press's time is known only to within
    /// the frame between them, which a double click's allowance adds.
    double poll_time_ = 0.0, prev_poll_time_ = 0.0;
    float last_press_x_ = -1e9f, last_press_y_ = -1e9f;
    bool capture_requested_ = false;
    uint64_t export_started_frame_ = 0;
    struct {
        std::string key;
        float aspect = 0.0f;
        render::OrbitCamera camera;
    } zoom_home_cache_;
};

}  // namespace neatfx::app
