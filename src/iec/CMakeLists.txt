# The interactive-evolution session (no GUI): what the editor (app/) drives. Not part of the
# game runtime, so a library of its own over neatfx_core and the search (docs/architecture.md,
# "Layers").
add_library(neatfx_iec STATIC
  session.cpp
  session_restore.cpp
  session_evolve.cpp
  session_slider.cpp
  session_listen.cpp
  session_file.cpp
  autosave.cpp
  session_autosave.cpp
)
target_compile_options(neatfx_iec PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_iec PUBLIC neatfx_core neatfx_search)
