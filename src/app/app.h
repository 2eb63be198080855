// The editor (paper §III-E, Fig. 4): a GLFW window with Dear ImGui over an iec::Session and the
// renderer. App owns the window, the session and the editor's view state, and is the Actions
// every panel changes things through; each panel owns its own state and draws from the session
// and a View (actions.h). The test hooks (--test-capture, --frames) are in README.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/actions.h"
#include "app/candidates.h"
#include "app/dialogs.h"
#include "app/favourites_panel.h"
#include "app/frame_rate.h"
#include "app/gallery_links.h"
#include "app/gallery_panel.h"
#include "app/help_overlay.h"
#include "app/history_panel.h"
#include "app/library_panel.h"
#include "app/input.h"
#include "app/main_screen.h"
#include "app/preferences.h"
#include "app/probe.h"
#include "app/settings_panel.h"
#include "app/toolbar.h"
#include "app/zoom_view.h"
#include "export/background.h"
#include "iec/session.h"
#include "iec/session_autosave.h"
#include "net/thread_pool.h"
#include "render/renderer.h"
#include "search/background.h"
#include "server/client.h"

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

/// True when $DISPLAY or $WAYLAND_DISPLAY is set and GLFW can initialise (it is terminated again).
bool display_available();

/// Opens the editor window and runs it until closed; the exit code (0, or 1 when no window or
/// GL 3.3 context could be made, with the reason on stderr).
int run_editor(const AppOptions& options);

/// A transient line in the status bar.
struct StatusMessage {
    std::string text;
    bool error = false;
    double until = 0.0;  ///< glfwGetTime() after which it fades
};

class App final : public Actions {
public:
    explicit App(AppOptions options);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    /// Window, GL, ImGui, session; false with *error when something cannot start.
    bool start(std::string* error);
    /// The main loop; returns the exit code.
    int run();

    // --- Actions (actions.h): each reports through the status bar ----------------------------
    void select(int slot, bool additive) override;
    void new_generation(iec::Steer steer) override;
    void slider() override;
    void set_change(double strength) override;
    void set_refine(bool on) override;
    void set_evolution(const iec::EvolutionSettings& evolution) override;
    void reset() override;
    void reset_as(fx::EffectClass cls) override;
    void undo() override;
    void redo() override;
    void go_to(int generation) override;
    void edit_candidates(std::span<const int> slots, std::span<const fx::EffectSettings> values,
                         const std::string& what, std::span<const fx::SettingField* const> pin) override;
    void unpin(const std::string& key) override;
    void clear_pins() override;
    void set_settings(const fx::EffectSettings& settings, const std::string& what) override;
    void toggle_star(int slot) override;
    void toggle_reject(int slot) override;
    void rename_favourite(int generation, int slot, const std::string& name) override;
    void unstar(int generation, int slot) override;
    void save_effect(const std::filesystem::path& typed, const std::string& name) override;
    void seed_from_star(int generation, int slot) override;
    void open_preset(const std::filesystem::path& path) override;
    void open_effect(const std::filesystem::path& typed) override;
    void start_export(int slot, exports::Request request) override;
    void cancel_export() override;
    void start_evolve_toward(const TowardTarget& target, double seconds) override;
    void cancel_evolve_toward() override;
    void start_publish(int slot, const PublishRequest& request) override;
    void open_gallery_seed(const evo::EffectAsset& effect, const std::string& gallery_id, const std::string& title) override;
    void zoom(int slot) override;
    void unzoom() override;
    void restart_all() override;
    void set_paused(bool paused) override;
    void step_once() override;
    void set_playback_speed(float speed) override;
    void set_help(bool shown) override;
    void set_preferences(const Preferences& prefs) override;
    void set_adaptive_quality(bool on) override;
    void error(const std::string& text) override;

private:
    /// What the panels read this frame besides the session.
    View view() const;
    /// Shows `result` (an iec action's "" or message) as an error, or `ok` when it is empty.
    void report(const std::string& result, const std::string& ok = "");
    void info(const std::string& text);
    /// The slot Save/Export act on: the zoomed one in zoom mode, else the first selected; -1.
    int target_slot() const;
    /// Where Open and Export start: the folder last used (preferences), else
    /// default_effects_dir(). Typed relative paths are inside it (files.cpp).
    std::filesystem::path effects_folder() const;
    /// Open and the library: the effect at `typed` seeds a new generation; `remember` makes it a
    /// recent file (and its folder Open's).
    void open_seed(const std::filesystem::path& typed, bool remember);
    /// How candidates are drawn now: the view preferences and the quality level.
    render::RenderStyle view_style() const;
    /// True while the keyboard belongs to a text field, a dialog, or one about to open: no
    /// shortcut fires then.
    bool keyboard_taken() const;
    void frame_ui();
    /// Renders this frame's ImGui draw data over the window's cleared framebuffer (no swap).
    void draw_imgui_frame();
    void handle_keys();
    /// Writes the preferences file when they changed and no control is being dragged.
    void save_prefs_if_changed();
    /// Prints the --bench-frames report.
    void print_bench() const;
    void open_session();
    /// The state a test checks (--test-capture): the session's, the view's and the probe's.
    nlohmann::json test_state() const;
    void write_test_state();
    void capture(const std::string& name);
    void set_title();
    void sync_candidates();
    /// Reports a finished export and drops it (each frame).
    void poll_export();
    /// Enters a finished search's nine (or reports its cancel or failure) and drops it (each frame).
    void poll_toward();
    /// Reports a finished publish (each frame): its link, or the server's message.
    void poll_publish();
    /// A publish that ends before it is sent (or after): counted, its message shown.
    void publish_failed(const std::string& message);

    AppOptions options_;
    GLFWwindow* window_ = nullptr;
    bool imgui_ready_ = false;

    iec::Session session_;
    std::optional<iec::SessionAutosave> disk_;  ///< where the session is kept, and its autosave
    net::ThreadPool pool_;
    Candidates candidates_{pool_};
    std::optional<render::Renderer> renderer_;
    uint64_t synced_revision_ = ~uint64_t{0};
    int synced_current_ = -1;

    // The editor's view state (View is its snapshot for the panels).
    Mode mode_ = Mode::Grid;
    int zoom_slot_ = 0;
    bool paused_ = false;
    bool step_once_ = false;
    float playback_speed_ = 1.0f;
    bool show_help_ = false;
    Preferences prefs_, saved_prefs_;  ///< view options, hint, folders (preferences.h); saved on change
    std::filesystem::path prefs_path_;
    FrameRate frame_rate_;  ///< frame times and the quality level they chose
    double fps_ = 0.0;
    uint64_t frame_ = 0;
    StatusMessage status_;
    std::string side_tab_;  ///< the side panel's open tab this frame ("Effect", ...)
    float side_tabs_width_ = 0;  ///< the side panel's width its tabs' whole names need, as last drawn (px)

    // The panels, each with its own state.
    Toolbar toolbar_;
    Dialogs dialogs_;
    MainScreen main_screen_;
    ZoomView zoom_view_;
    SettingsPanel settings_panel_;
    HistoryPanel history_panel_;
    LibraryPanel library_panel_;
    GalleryPanel gallery_panel_;
    Thumbnails thumbnails_;  ///< the pictures of the history, the file browser and the library
    FavouritesPanel favourites_panel_;
    HelpOverlay help_overlay_;

    InputQueue input_;
    Probe probe_;  ///< where the panels drew this frame (--test-capture)

    /// The running export (on its own thread and EGL context), if any.
    std::unique_ptr<exports::BackgroundExport> export_job_;
    uint64_t export_started_frame_ = 0;
    /// The last finished export, for --test-capture's state.json.
    struct ExportRecord {
        int count = 0;               ///< exports finished this run
        std::string outcome;         ///< "written", "cancelled" or "failed"
        std::string path;            ///< its output file
        uint64_t frames_during = 0;  ///< window frames drawn while it ran
    } last_export_;

    /// The running Evolve toward (on its own thread and thread pool), if any, and its target's name.
    std::unique_ptr<search::BackgroundSearch> toward_job_;
    std::string toward_name_;
    uint64_t toward_started_frame_ = 0;
    double toward_cancel_asked_ = 0.0;  ///< glfwGetTime() of the Cancel
    /// The last finished Evolve toward, for --test-capture's state.json.
    struct TowardRecord {
        int count = 0;               ///< searches ended this run
        std::string outcome;         ///< "entered", "cancelled" or "failed"
        std::string target;          ///< its target's name
        size_t evaluations = 0;      ///< candidates it tried
        double start = 0.0;          ///< the closest distance of its first nine random candidates
        uint64_t frames_during = 0;  ///< window frames drawn while it ran
        int cancel_ms = 0;           ///< from Cancel to the first frame that saw it end
    } last_toward_;

    /// The publish on its way (a thread of its own, std::async), what it publishes and where.
    std::future<server::PublishAnswer> publish_job_;
    std::string publish_server_, publish_lineage_;
    uint64_t publish_started_frame_ = 0;
    /// Lineage id -> gallery id of each effect opened from the gallery or published in this run:
    /// what Publish's "Branch of" looks for among a candidate's ancestors (gallery_links.h).
    /// The last publish, for the Publish dialog and --test-capture's state.json.
    struct PublishRecord {
        int count = 0;               ///< publishes answered or refused this run
        std::string outcome;         ///< "published" or "failed"
        std::string id, url, error;  ///< the new effect's gallery id and page; or why not
        uint64_t frames_during = 0;  ///< window frames drawn while it ran
    } last_publish_;

    int capture_count_ = 0;
    bool capture_requested_ = false;
    std::string last_state_;
    std::string title_;
};

}  // namespace neatfx::app
