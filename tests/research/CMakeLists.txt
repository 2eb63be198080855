# research/ (src/research/): the XOR experiment, the graph walk and the evolvability benchmark's
# summary, in an executable of their own over neatfx_research.
add_executable(test_research
  test_xor.cpp
  test_graph_walk.cpp
  test_evolve.cpp
)
target_compile_options(test_research PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_research PRIVATE ${PROJECT_SOURCE_DIR})  # tests/neat, tests/net helpers
target_link_libraries(test_research PRIVATE neatfx_research GTest::gtest_main)
gtest_discover_tests(test_research DISCOVERY_TIMEOUT 60)
