# Golden-image and export tests, rendered headless through EGL (Mesa llvmpipe where there is no
# GPU); no display needed. Goldens: golden/*.png, refreshed on purpose with
# NEATFX_UPDATE_GOLDENS=1 (see render_test_util.h).
find_package(GIF 5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_executable(test_render
  test_render_golden.cpp
  test_render_sheets.cpp
  test_geometry.cpp
  test_framing.cpp
)
target_compile_options(test_render PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_render PRIVATE NEATFX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                           NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(test_render PRIVATE neatfx_render neatfx_core GIF::GIF PkgConfig::EPOXY GTest::gtest_main)
# No leak suppressions are needed under ASan: the EGL display is never terminated (see
# render/gl_context.cpp), which is also what keeps Mesa from leaking while unloading its driver.
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)

# The CLI's rendering commands, run as a user would.
add_test(NAME cli_render
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_render_cli.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_render)
# LeakSanitizer's tracer can crash (signal 11) at the exit of a process whose llvmpipe threads
# are still winding down (seen once under load, after a successful `grid`), as with GLX in
# tests/app; leaks are checked by the in-process tests above, which keep their EGL display.
set_tests_properties(cli_render PROPERTIES TIMEOUT 180 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# The generated network as a GLSL 4.3 compute shader on the headless context (llvmpipe here)
# against the CPU reference. Release pass only, like the Godot test.
if(NOT NEATFX_SANITIZE)
  add_executable(test_gpu_network test_gpu_network.cpp test_gpu_system.cpp test_gpu_draw.cpp)
  target_compile_options(test_gpu_network PRIVATE ${NEATFX_WARNINGS})
  target_include_directories(test_gpu_network PRIVATE ${PROJECT_SOURCE_DIR})  # tests/fx/minimal_effect.h
  target_compile_definitions(test_gpu_network PRIVATE NEATFX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                             NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_gpu_network PRIVATE neatfx_render neatfx_shader neatfx_core PkgConfig::EPOXY GTest::gtest_main)
  gtest_discover_tests(test_gpu_network DISCOVERY_TIMEOUT 60)
endif()

# `neatfx bench gpu --json` runs and reports both paths (a smoke test: it checks the report's
# shape and that both rates and both frame rates are positive, never a speed).
if(NOT NEATFX_SANITIZE)
  add_test(NAME cli_bench_gpu
           COMMAND sh -c "out=$(\"$1\" bench gpu --json --particles 1000,3000 --seconds 0.01) && echo \"$out\" | jq -e '.benchmark == \"gpu\" and (.results | length == 2) and all(.results[]; .gpu_updates_per_s > 0 and .cpu_updates_per_s > 0 and .gpu_steps >= 1 and .gpu_frames_per_s > 0 and .cpu_frames_per_s > 0)'"
                   sh $<TARGET_FILE:neatfx>)
  set_tests_properties(cli_bench_gpu PROPERTIES TIMEOUT 120)
endif()
