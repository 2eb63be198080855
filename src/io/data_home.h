// Where neatfx keeps its own files (the session, the gallery server's database): the XDG data
// folder, $XDG_DATA_HOME when it is an absolute path, else ~/.local/share.
#pragma once

#include <filesystem>

namespace neatfx::io {

/// $XDG_DATA_HOME (absolute), else $HOME/.local/share, else "" (no home: callers fall back).
std::filesystem::path data_home();

}  // namespace neatfx::io
