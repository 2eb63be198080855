add_executable(test_neat
  test_genome.cpp
  test_markings.cpp
  test_mutation.cpp
  test_crossover.cpp
)
target_compile_options(test_neat PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_neat PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_neat PRIVATE neatfx_core GTest::gtest_main)
gtest_discover_tests(test_neat DISCOVERY_TIMEOUT 60)
