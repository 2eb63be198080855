# The export module (src/export/): run_export and BackgroundExport, headless through EGL (Mesa
# llvmpipe where there is no GPU); no display needed.
find_package(GIF 5 REQUIRED)
add_executable(test_export
  test_export.cpp
  test_background.cpp
)
target_compile_options(test_export PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_export PRIVATE neatfx_export GIF::GIF GTest::gtest_main)
gtest_discover_tests(test_export DISCOVERY_TIMEOUT 60)
