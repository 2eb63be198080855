# clip/ (src/clip/): reading reference clips, the good kinds made here with render's writers, and
# every bad case's error. No GL.
add_executable(test_clip
  test_clip.cpp
)
target_compile_options(test_clip PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_clip PRIVATE neatfx_clip GTest::gtest_main)
gtest_discover_tests(test_clip DISCOVERY_TIMEOUT 60)
