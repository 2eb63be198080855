# headless_c: plain C99 that loads (or makes) an effect, steps it and prints particle counts.
# Built two ways:
#   - inside the neatfx build (add_subdirectory from examples/): links the in-tree neatfx::neatfx;
#   - standalone, as a game would, against an installed neatfx:
#       cmake -S examples/headless_c -B build-hc -DCMAKE_PREFIX_PATH=/where/neatfx/is/installed
#     (-DNEATFX_STATIC=ON links neatfx::neatfx_static instead of the shared library).
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(headless_c LANGUAGES C)
  option(NEATFX_STATIC "Link libneatfx.a instead of libneatfx.so" OFF)
  find_package(neatfx 0.1 REQUIRED)
  set(neatfx_target neatfx::neatfx)
  if(NEATFX_STATIC)
    enable_language(CXX)  # the static runtime is C++ inside: link with the C++ driver
    set(neatfx_target neatfx::neatfx_static)
  endif()
else()
  set(neatfx_target neatfx::neatfx)
endif()

add_executable(headless_c main.c)
set_target_properties(headless_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(headless_c PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(headless_c PRIVATE ${neatfx_target})
if(NEATFX_SANITIZE)
  # UBSan's C++ checks inside libneatfx.so need the C++ sanitizer runtime: link with clang++.
  set_target_properties(headless_c PROPERTIES LINKER_LANGUAGE CXX)
endif()
