// The Save, Open and Export dialogs (a path field; Save and Open with a file browser, Save
// starting in the effects folder and Open in the folder last used; Save and Export ask before
// replacing a file; the export runs in the background), the export's progress bar with its
// Cancel button at the start of the status bar, and Evolve toward's and Publish's dialogs.
#pragma once

#include <string>

#include "app/actions.h"
#include "app/file_browser.h"
#include "app/probe.h"
#include "app/thumbnails.h"
#include "app/publish_dialog.h"
#include "app/toward_dialog.h"

namespace neatfx::app {

struct Dialogs {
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
    FileBrowser open_browser, save_browser;  ///< each keeps its folder while the editor runs
    TowardDialog toward;  ///< Evolve toward (toward_dialog.h)
    PublishDialog publish;  ///< Publish to a gallery server (publish_dialog.h)

    /// Ctrl+S, Ctrl+O, Ctrl+E and the toolbar's buttons: the dialog opens next frame.
    void RequestSave(const iec::Session& session, const View& view, Actions& act);
    void RequestOpen(const View& view);
    void RequestExport(const iec::Session& session, const View& view, Actions& act);
    /// The popups, Evolve toward's and Publish's too (every frame, after the rest of the UI).
    void Draw(const iec::Session& session, const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe);
    /// The running export's phase, counts and progress bar, and its Cancel button.
    void DrawExportProgress(const View& view, Actions& act, Probe& probe);
};

}  // namespace neatfx::app
