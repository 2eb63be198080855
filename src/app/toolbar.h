// The toolbar (New generation, Reset, Undo, Redo, Save, Open, Export, Play/Pause, Step,
// Restart, speed), its path dialogs (an ImGui path field defaulting to the effects folder), the
// export of the selected candidate (PNG, GIF, flipbook, with a progress bar) and the keyboard
// help overlay (F1 or ?).
#pragma once

#include <functional>
#include <string>

namespace neatfx::app {

class App;

enum class ExportKind { Png, Gif, Flipbook };

/// An export asked for in the dialog; run by App between frames (it blocks, drawing progress).
struct ExportJob {
    ExportKind kind = ExportKind::Png;
    int slot = 0;
    std::string path;
    int size = 512;    ///< pixels (a flipbook: each cell)
    int frames = 48;   ///< GIF frames; a flipbook has 8x8 (or the nearest square grid)
    float fps = 24.0f;
};

/// Renders candidate `slot` of the current generation offscreen through the renderer (the
/// window's context) and writes it; `progress(done, total)` is called as frames are made.
/// Returns "" or a message.
std::string run_export(App& app, const ExportJob& job, const std::function<void(int, int)>& progress);

struct Toolbar {
    bool open_save = false, open_open = false, open_export = false;  ///< popups to open next frame
    char save_path[1024] = "";
    char save_name[256] = "";
    char open_path[1024] = "";
    char export_path[1024] = "";
    int export_kind = 0;  ///< ExportKind
    int export_size = 512;
    int export_frames = 48;
    float export_fps = 24.0f;
    void Draw(App& app);
    /// The popups (called every frame, after the rest of the UI).
    void DrawDialogs(App& app);
    void RequestSave(App& app);
    void RequestOpen(App& app);
    void RequestExport(App& app);
};

struct HelpOverlay {
    void Draw(App& app);
};


}  // namespace neatfx::app
