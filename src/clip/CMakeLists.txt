# clip/: reference clips (GIF, a folder of PNG frames, a flipbook sheet) read into frames, for the
# search toward a clip: the image descriptor, the CPU splat, the clip as a target. Over render/
# for its images and camera; linked by the CLI, the benchmarks and the tests.
find_package(GIF 5 REQUIRED)
add_library(neatfx_clip STATIC
  clip.cpp
  descriptor.cpp
  target.cpp
)
target_compile_options(neatfx_clip PRIVATE ${NEATFX_WARNINGS})
target_compile_options(neatfx_clip PRIVATE -ffp-contract=off)
target_link_libraries(neatfx_clip PUBLIC neatfx_render neatfx_core PRIVATE GIF::GIF nlohmann_json::nlohmann_json)
