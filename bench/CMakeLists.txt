# Google Benchmark targets. `neatfx bench net` (src/cli/cmd_bench.cpp) measures the same figures
# in one run and prints them as a table or JSON.
add_executable(neatfx_bench_net bench_net.cpp)
target_compile_options(neatfx_bench_net PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(neatfx_bench_net PRIVATE NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(neatfx_bench_net PRIVATE neatfx_research benchmark::benchmark)
set_target_properties(neatfx_bench_net PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# `neatfx bench sim` (src/cli/cmd_bench_sim.cpp) measures the same figures in one run.
add_executable(neatfx_bench_sim bench_sim.cpp)
target_compile_options(neatfx_bench_sim PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(neatfx_bench_sim PRIVATE NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(neatfx_bench_sim PRIVATE neatfx_research benchmark::benchmark)
set_target_properties(neatfx_bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The editor's autosave: session copy, session_to_text and the atomic write, at 10-300 generations.
add_executable(neatfx_bench_session bench_session.cpp)
target_compile_options(neatfx_bench_session PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_bench_session PRIVATE neatfx_iec benchmark::benchmark)
set_target_properties(neatfx_bench_session PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The behaviour descriptor guided variation runs per pool candidate, per class on one core.
add_executable(neatfx_bench_descriptor bench_descriptor.cpp)
target_compile_options(neatfx_bench_descriptor PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_bench_descriptor PRIVATE neatfx_core benchmark::benchmark)
set_target_properties(neatfx_bench_descriptor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# What the designer waits for: a reset and a new generation 30 generations in, per class, 2 cores.
add_executable(neatfx_bench_generation bench_generation.cpp)
target_compile_options(neatfx_bench_generation PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_bench_generation PRIVATE neatfx_core benchmark::benchmark)
set_target_properties(neatfx_bench_generation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
