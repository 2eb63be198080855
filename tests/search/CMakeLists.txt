# search/ (src/search/): speciation, the NEAT population loop and the search toward a target,
# in the background too.
add_executable(test_search
  test_species.cpp
  test_population.cpp
  test_target_search.cpp
  test_background.cpp
)
target_compile_options(test_search PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_search PRIVATE ${PROJECT_SOURCE_DIR})  # tests/neat helpers
# neatfx_research for the XOR settings and fitness the determinism test runs the loop with.
target_link_libraries(test_search PRIVATE neatfx_search neatfx_research GTest::gtest_main)
gtest_discover_tests(test_search DISCOVERY_TIMEOUT 60)
