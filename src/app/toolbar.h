// The toolbar (New generation, Reset, Undo, Redo, Save, Open, Export, Play/Pause, Step,
// Restart, speed; then the steering row: change size, fine-tune, More like this, Surprise me), its path dialogs (an ImGui path field defaulting to the effects folder), the
// export dialog (PNG, GIF, flipbook; the export runs in the background) with its progress bar
// and Cancel button in the status bar, and the keyboard help overlay (F1 or ?).
#pragma once

#include <string>

namespace neatfx::app {

class App;

struct Toolbar {
    bool open_save = false, open_open = false, open_export = false;  ///< popups to open next frame
    bool text_pending = false;  ///< a dialog's path field is about to take the keyboard
    std::string replace_asked;  ///< the existing file Save or Export asked once to replace
    char save_path[1024] = "";
    char save_name[256] = "";
    char open_path[1024] = "";
    char export_path[1024] = "";
    int export_kind = 0;  ///< 0 PNG, 1 GIF, 2 flipbook
    int export_size = 512;
    int export_frames = 48;
    float export_fps = 24.0f;
    void Draw(App& app);
    /// The second row: small / medium / large change, fine-tune, More like this, Surprise me.
    void DrawSteering(App& app);
    /// The View button's menu: floor grid, background, glow, shared camera, smoothness.
    void DrawViewMenu(App& app);
    /// The popups (called every frame, after the rest of the UI).
    void DrawDialogs(App& app);
    void RequestSave(App& app);
    void RequestOpen(App& app);
    void RequestExport(App& app);
    /// The running export's phase, counts and progress bar, and its Cancel button (the start of
    /// the status bar's line while an export runs).
    void DrawExportProgress(App& app);
};

struct HelpOverlay {
    void Draw(App& app);
};

}  // namespace neatfx::app
