// The XDG data folder (data_home.h).
#include "io/data_home.h"

#include <cstdlib>

namespace neatfx::io {

std::filesystem::path data_home() {
    if (const char* x = std::getenv("XDG_DATA_HOME"); x != nullptr && *x == '/') return x;
    if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return std::filesystem::path(h) / ".local/share";
    return {};
}

}  // namespace neatfx::io
