include(GoogleTest)
add_executable(test_net
  test_activation.cpp
  test_program.cpp
  test_reference.cpp
  test_batched.cpp
  test_thread_pool.cpp
)
target_compile_options(test_net PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_net PRIVATE neatfx_core GTest::gtest_main)
gtest_discover_tests(test_net DISCOVERY_TIMEOUT 60)
