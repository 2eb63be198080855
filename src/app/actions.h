// What a panel gets besides the session (read-only) and its own state: View, the editor's state
// it reads this frame, and Actions, the one path every change of the editor goes through (App
// implements it: each action's outcome shows in the status bar, the session autosaves at the end
// of the frame). Dear ImGui's ExampleAppLog is the model: a panel owns its state, and Draw() gets
// only what it draws.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "app/gallery_links.h"
#include "app/preferences.h"
#include "evo/asset.h"
#include "export/background.h"
#include "iec/session.h"
#include "render/renderer.h"
#include "search/background.h"

namespace neatfx::app {

enum class Mode { Grid, Zoom };

/// What "Evolve toward" aims at (toward_dialog.h picks it).
struct TowardTarget {
    enum class Kind { Candidate, Star, File };
    Kind kind = Kind::Candidate;
    int generation = 0;          ///< Star: the starred candidate's generation
    int slot = 0;                ///< Candidate: a slot of the generation on screen; Star: its slot
    std::filesystem::path file;  ///< File: a typed path (made full as Open's), an effect or a clip
    std::string camera;          ///< File, a clip: its camera "yaw,pitch,dist" as typed; "" framed automatically
};

/// What Publish sends (publish_dialog.h fills it in).
struct PublishRequest {
    std::string title;
    std::string server;  ///< "http://host:port"
    std::string token;
    std::string parent;  ///< the gallery id it branches from; "" for none
};

/// The editor's state a panel reads, besides the session (App fills it in each frame).
struct View {
    Mode mode = Mode::Grid;
    int zoom_slot = 0;
    int target_slot = -1;  ///< what Save, Export and F act on: the zoomed slot, else the first selected; -1
    bool paused = false;
    float playback_speed = 1.0f;  ///< animation speed, times real time
    bool show_help = false;
    const exports::BackgroundExport* export_job = nullptr;  ///< the running export, if any
    const search::BackgroundSearch* toward_job = nullptr;  ///< the running Evolve toward, if any
    std::string toward_name;  ///< what it searches toward ("fire", "candidate 3")
    double fps = 0.0;
    int quality_level = 0;  ///< frame_rate.h's drawing level
    bool adaptive_quality = true;
    const Preferences* prefs = nullptr;  ///< never null while panels draw
    std::filesystem::path effects_folder;  ///< where Open and Export start: the folder last used
    std::filesystem::path effects_home;    ///< the effects folder (XDG data): where Save starts
    std::filesystem::path session_path;
    render::RenderStyle style;  ///< how candidates are drawn now
    std::string target_look;    ///< the target slot's caption words ("rising orange swirl"); "" for none
    bool publishing = false;    ///< a publish is on its way
    int publish_count = 0;      ///< publishes answered (or failed) in this run
    std::string publish_error;  ///< the last one's failure; "" when it was published
};

class Actions {
public:
    // --- the session: each reports its outcome -----------------------------------------------
    virtual void select(int slot, bool additive) = 0;
    /// "Not this": rejects candidate `slot`, or takes the rejection back (-1: the cell under the
    /// mouse, else the target slot).
    virtual void toggle_reject(int slot) = 0;
    virtual void new_generation(iec::Steer steer) = 0;
    /// The slider gallery: nine steps from the first selected candidate to the second, or from
    /// candidate 1 (the parent) to the one selected.
    virtual void slider() = 0;
    /// The strength control's step (words.h: small, medium, large), for later generations.
    virtual void set_change(double strength) = 0;
    virtual void set_refine(bool on) = 0;
    virtual void set_evolution(const iec::EvolutionSettings& evolution) = 0;
    virtual void reset() = 0;
    /// A reset in another class; one undo step.
    virtual void reset_as(fx::EffectClass cls) = 0;
    virtual void undo() = 0;
    virtual void redo() = 0;
    virtual void go_to(int generation) = 0;
    /// Gene edits of some candidates (`values[k]` for `slots[k]`); `what` names them, and the
    /// rows of `pin` (the ones the designer set) become pinned.
    virtual void edit_candidates(std::span<const int> slots, std::span<const fx::EffectSettings> values,
                                 const std::string& what, std::span<const fx::SettingField* const> pin) = 0;
    /// Takes the pin off setting `key` / off every setting (one undo step each).
    virtual void unpin(const std::string& key) = 0;
    virtual void clear_pins() = 0;
    /// The fields shared by all nine; `what` names them.
    virtual void set_settings(const fx::EffectSettings& settings, const std::string& what) = 0;
    /// Stars candidate `slot` of the generation on screen, or removes its star (-1: the target slot).
    virtual void toggle_star(int slot) = 0;
    virtual void rename_favourite(int generation, int slot, const std::string& name) = 0;
    virtual void unstar(int generation, int slot) = 0;
    /// Starts a search toward `target` for `seconds` in the background (one at a time, on threads
    /// of its own); when it ends, its nine enter the history as one branch (one undo step).
    virtual void start_evolve_toward(const TowardTarget& target, double seconds) = 0;
    /// Stops the running search; the session stays as it was.
    virtual void cancel_evolve_toward() = 0;

    // --- files ---------------------------------------------------------------------------------
    /// A typed path is made full (preferences.h) and Save adds .neatfx.
    virtual void save_effect(const std::filesystem::path& typed, const std::string& name) = 0;
    virtual void open_effect(const std::filesystem::path& typed) = 0;
    /// open_effect of a preset: not a recent file, and Open's folder stays where it was.
    virtual void open_preset(const std::filesystem::path& path) = 0;
    /// A new generation seeded by a starred candidate (slot 1 it, eight mutants), as Open does.
    virtual void seed_from_star(int generation, int slot) = 0;
    /// Publishes candidate `slot` to a gallery server in the background (one at a time); the
    /// answer shows in the status bar, and the server and token become the preferences'.
    virtual void start_publish(int slot, const PublishRequest& request) = 0;
    /// A gallery effect (already through the strict loader) seeds a new generation, as Open
    /// does; `gallery_id` is remembered for Publish's "Branch of".
    virtual void open_gallery_seed(const evo::EffectAsset& effect, const std::string& gallery_id, const std::string& title) = 0;
    /// Starts exporting candidate `slot` in the background (one export at a time).
    virtual void start_export(int slot, exports::Request request) = 0;
    virtual void cancel_export() = 0;

    // --- the view ------------------------------------------------------------------------------
    virtual void zoom(int slot) = 0;
    virtual void unzoom() = 0;
    virtual void restart_all() = 0;
    virtual void set_paused(bool paused) = 0;
    virtual void step_once() = 0;
    virtual void set_playback_speed(float speed) = 0;
    virtual void set_help(bool shown) = 0;
    virtual void set_preferences(const Preferences& prefs) = 0;
    virtual void set_adaptive_quality(bool on) = 0;
    /// A message in the status bar, as an error.
    virtual void error(const std::string& text) = 0;

protected:
    ~Actions() = default;
};

}  // namespace neatfx::app
