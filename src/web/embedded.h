// The files of src/web/ that are compiled into the binary (made by CMake from the real files:
// src/web/CMakeLists.txt), for web/assets.cpp.
#pragma once

#include <string_view>

namespace neatfx::web {

extern const std::string_view kPreviewJs;  ///< src/web/preview.js
extern const std::string_view kMeshJs;     ///< src/web/mesh.js
extern const std::string_view kStyleCss;   ///< src/web/style.css

}  // namespace neatfx::web
