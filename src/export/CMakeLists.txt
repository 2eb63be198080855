# export/: an effect exported to files (PNG, GIF, flipbook) in a headless context of its own,
# with progress and cancellation, and the background job the editor runs it in; the Godot 3 and
# Godot 4 scene exports. Over neatfx_render, neatfx_shader and neatfx_core; it never includes
# iec/, app/ or cli/.
add_library(neatfx_export STATIC
  background.cpp
  export.cpp
  godot.cpp
  godot4.cpp
  godot_scene.cpp
)
target_compile_options(neatfx_export PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_export PUBLIC neatfx_render neatfx_shader neatfx_core Threads::Threads)
