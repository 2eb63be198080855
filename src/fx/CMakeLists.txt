target_sources(neatfx_core PRIVATE
  effect.cpp
  kernels.cpp
  layout.cpp
  settings.cpp
  settings_schema.cpp
  shapes.cpp
  system.cpp
  system_readback.cpp
  system_update.cpp
)
# The plane pass's sqrt vectorises only without errno (no other relaxation: NaN checks stay).
set_source_files_properties(system_update.cpp TARGET_DIRECTORY neatfx_core PROPERTIES COMPILE_OPTIONS -fno-math-errno)
