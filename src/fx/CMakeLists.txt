target_sources(neatfx_core PRIVATE
  class_beam.cpp
  class_generic.cpp
  class_plane.cpp
  class_trail.cpp
  effect.cpp
  effect_class.cpp
  heap.cpp
  kernels.cpp
  layout.cpp
  settings.cpp
  settings_schema.cpp
  shapes.cpp
  system.cpp
  system_readback.cpp
  system_update.cpp
)
# The plane's distance pass's sqrt vectorises only without errno (no other relaxation: NaN checks stay).
set_source_files_properties(class_plane.cpp TARGET_DIRECTORY neatfx_core PROPERTIES COMPILE_OPTIONS -fno-math-errno)
