include(GoogleTest)
add_executable(test_io
  test_genome_json.cpp
  test_effect_file.cpp
  test_file_format_doc.cpp
  test_atomic_write.cpp
  test_readable_text.cpp
)
target_compile_options(test_io PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(test_io PRIVATE NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_io PRIVATE neatfx_core GTest::gtest_main)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)
