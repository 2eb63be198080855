# app/: the editor window (GLFW + Dear ImGui 1.86 over iec/ and render/). The ImGui GLFW and
# OpenGL 3 backends ship as sources in libimgui-dev's examples; they are compiled here into a
# library of their own, so that the OpenGL 3 backend's private GL loader
# (imgui_impl_opengl3_loader.h) never meets epoxy, which every other GL file here uses.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(APP_EPOXY REQUIRED IMPORTED_TARGET epoxy)

set(NEATFX_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Folder holding imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp (or .cpp.gz)")
set(_backend_sources)
foreach(_name imgui_impl_glfw imgui_impl_opengl3)
  if(EXISTS ${NEATFX_IMGUI_BACKENDS_DIR}/${_name}.cpp)
    list(APPEND _backend_sources ${NEATFX_IMGUI_BACKENDS_DIR}/${_name}.cpp)
  elseif(EXISTS ${NEATFX_IMGUI_BACKENDS_DIR}/${_name}.cpp.gz)
    # Debian may compress documentation: unpack it into the build tree once.
    set(_out ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/${_name}.cpp)
    if(NOT EXISTS ${_out})
      file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends)
      execute_process(COMMAND gzip -dc ${NEATFX_IMGUI_BACKENDS_DIR}/${_name}.cpp.gz
                      OUTPUT_FILE ${_out} RESULT_VARIABLE _rc)
      if(NOT _rc EQUAL 0)
        message(FATAL_ERROR "cannot unpack ${_name}.cpp.gz")
      endif()
    endif()
    list(APPEND _backend_sources ${_out})
  else()
    message(FATAL_ERROR "${_name}.cpp not found in ${NEATFX_IMGUI_BACKENDS_DIR} (install libimgui-dev)")
  endif()
endforeach()

add_library(neatfx_imgui_backends STATIC ${_backend_sources})
target_include_directories(neatfx_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(neatfx_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW3 ${CMAKE_DL_LIBS})
if(NEATFX_SANITIZE)
  # ImGui 1.86's imgui_impl_opengl3_loader.h declares `GL3WglProc ptr[53]` but loads 54 names: the
  # last store lands inside the union (its struct has 54 members), yet UBSan's bounds check stops
  # the program. Upstream bug in third-party code; everything else keeps the full sanitizers.
  target_compile_options(neatfx_imgui_backends PRIVATE -fno-sanitize=bounds)
endif()

# The pure parts (no GL, no ImGui) in a library of their own, so unit tests link nothing else.
add_library(neatfx_app_core STATIC folder_listing.cpp frame_rate.cpp gallery_links.cpp history_tree.cpp network_graph.cpp preferences.cpp probe.cpp settings_edit.cpp words.cpp)
target_compile_options(neatfx_app_core PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_app_core PUBLIC neatfx_core nlohmann_json::nlohmann_json)

add_library(neatfx_app STATIC
  app.cpp
  candidates.cpp
  dialogs.cpp
  favourites_panel.cpp
  file_browser.cpp
  files.cpp
  gallery.cpp
  gallery_panel.cpp
  help_overlay.cpp
  history_panel.cpp
  thumbnails.cpp
  input.cpp
  library_panel.cpp
  main_screen.cpp
  number_field.cpp
  publish_dialog.cpp
  settings_panel.cpp
  shortcuts.cpp
  style.cpp
  test_hooks.cpp
  toolbar.cpp
  toward.cpp
  toward_dialog.cpp
  zoom_view.cpp
)
target_compile_options(neatfx_app PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(neatfx_app PRIVATE NEATFX_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
target_link_libraries(neatfx_app PUBLIC neatfx_app_core neatfx_iec neatfx_search neatfx_render neatfx_export neatfx_clip neatfx_server neatfx_imgui_backends
                      PkgConfig::APP_EPOXY nlohmann_json::nlohmann_json)
