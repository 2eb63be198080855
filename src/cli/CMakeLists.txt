add_executable(neatfx
  main.cpp
  cmd_xor.cpp
  cmd_bench.cpp
  cmd_bench_sim.cpp
  cmd_bench_variety.cpp
  cmd_bench_evolve.cpp
  cmd_bench_evolve_to.cpp
  cmd_random.cpp
  cmd_mutate.cpp
  cmd_offspring.cpp
  cmd_evolve_to.cpp
  cmd_cross.cpp
  cmd_validate.cpp
  cmd_info.cpp
  cmd_export.cpp
  cmd_bench_gpu.cpp
  cmd_render.cpp
  cmd_flipbook.cpp
  cmd_grid.cpp
  render_cli_util.cpp
  cmd_serve.cpp
  cmd_bench_serve.cpp
)
target_compile_options(neatfx PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx PRIVATE neatfx_core neatfx_search neatfx_research neatfx_render neatfx_shader neatfx_export neatfx_clip neatfx_iec neatfx_app neatfx_server neatfx_web CLI11::CLI11 nlohmann_json::nlohmann_json)
# `neatfx bench` finds bench/genomes in the source tree by default.
set_source_files_properties(cmd_bench.cpp cmd_bench_sim.cpp cmd_bench_evolve.cpp cmd_bench_evolve_to.cpp cmd_bench_gpu.cpp PROPERTIES COMPILE_DEFINITIONS NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(neatfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
