// The editor's view preferences (ground grid, background, glow, grid cell size, one camera for
// all nine, trail ribbons, GPU simulation), whether the first-run hint was used, the folders of
// the file browser, and the gallery server and publishing token: a small JSON file in the XDG
// config folder, read at start and written (mode 0600: it holds the token) when something changes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace neatfx::app {

inline constexpr size_t kMaxRecentFolders = 8;
inline constexpr size_t kMaxRecentFiles = 12;
inline constexpr size_t kMaxGalleryField = 1024;  ///< bytes of the server address or the token

struct Preferences {
    bool ground_grid = true;                            ///< a floor under every effect
    float grid_spacing = 0.0f;                          ///< units between grid lines; 0 = fitted to each effect
    glm::vec4 background{0.02f, 0.02f, 0.035f, 1.0f};  ///< rgb 0..1
    float glow = 1.6f;                                  ///< RenderStyle::intensity
    bool shared_camera = false;                         ///< one camera frames all nine alike
    bool trail_ribbon = true;                           ///< trails as ribbons (false: the paper's dots)
    bool hint_done = false;                             ///< the designer made a first generation
    bool adaptive_quality = true;                       ///< cheaper drawing when frames get slow
    bool gpu_simulation = false;                        ///< generic candidates simulated on the graphics card
    std::string last_folder;                            ///< Save, Open, Export and the library
    std::vector<std::string> recent_folders;            ///< newest first, at most kMaxRecentFolders
    std::vector<std::string> recent_files;              ///< effects opened or saved, newest first, at most kMaxRecentFiles
    std::string gallery_server;                         ///< Publish's and the Gallery tab's server ("http://host:port")
    std::string gallery_token;                          ///< Publish's token (neatfx serve --add-user); the one secret here

    friend bool operator==(const Preferences&, const Preferences&) = default;
};

/// $XDG_CONFIG_HOME/neatfx/preferences.json, else ~/.config/neatfx/preferences.json; empty
/// when neither variable gives an absolute folder (nothing is then read or written).
std::filesystem::path preferences_path();

/// The file's preferences; defaults for a missing file, and for each field that is missing or
/// not valid (`*warning` then says which, once).
Preferences load_preferences(const std::filesystem::path& path, std::string* warning = nullptr);
/// Written atomically with mode 0600 (it holds the publishing token; the umask may only take
/// more away), the folder created. "" or the error.
std::string save_preferences(const std::filesystem::path& path, const Preferences& prefs);

/// The folder Save, Open and Export start in: the last one used when it still exists, else
/// `fallback`.
std::filesystem::path start_folder(const Preferences& prefs, const std::filesystem::path& fallback);
/// A typed path made full: "~/" is $HOME, a relative path is inside `folder`; "" stays "".
std::filesystem::path full_path(const std::string& typed, const std::filesystem::path& folder);
/// full_path for Save: ".neatfx" added when the name has another ending or none ("campfire");
/// "" and a folder ("fx/") stay as they are.
std::filesystem::path effect_file_path(const std::string& typed, const std::filesystem::path& folder);

/// `folder` first in the recent list (moved up when there), trimmed to kMaxRecentFolders; it
/// becomes the last folder too.
void remember_folder(Preferences& prefs, const std::string& folder);
/// `file` first in the recent files (moved up when there), trimmed to kMaxRecentFiles; its
/// folder is remembered too.
void remember_file(Preferences& prefs, const std::filesystem::path& file);

}  // namespace neatfx::app
