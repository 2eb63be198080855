add_executable(test_iec
  test_session.cpp
  test_session_breeding.cpp
  test_session_file.cpp
  test_session_evolve.cpp
  test_autosave.cpp
  test_session_autosave.cpp
  test_session_marks.cpp
  test_session_listen.cpp
  test_session_pins.cpp
  test_session_gallery.cpp
)
target_include_directories(test_iec PRIVATE ${PROJECT_SOURCE_DIR})  # tests/fx/minimal_effect.h
target_compile_options(test_iec PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(test_iec PRIVATE NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           NEATFX_BINARY="$<TARGET_FILE:neatfx>")
add_dependencies(test_iec neatfx)  # the CLI-equals-session test runs the binary
target_link_libraries(test_iec PRIVATE neatfx_iec GTest::gtest_main)
gtest_discover_tests(test_iec DISCOVERY_TIMEOUT 60)
