add_executable(test_fx
  test_effect.cpp
  test_effect_class.cpp
  test_shapes.cpp
  test_generic.cpp
  test_life.cpp
  test_beam.cpp
  test_plane.cpp
  test_trail.cpp
  test_step.cpp
  test_time.cpp
)
target_compile_options(test_fx PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_fx PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_fx PRIVATE neatfx_core GTest::gtest_main)
gtest_discover_tests(test_fx DISCOVERY_TIMEOUT 60)
