# Golden-image and export tests, rendered headless through EGL (Mesa llvmpipe where there is no
# GPU); no display needed. Goldens: golden/*.png, refreshed on purpose with
# NEATFX_UPDATE_GOLDENS=1 (see render_test_util.h).
find_package(GIF 5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_executable(test_render
  test_render_golden.cpp
  test_render_exports.cpp
  test_geometry.cpp
)
target_compile_options(test_render PRIVATE ${NEATFX_WARNINGS})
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
