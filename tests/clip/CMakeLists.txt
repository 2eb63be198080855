# clip/ (src/clip/): reading reference clips, the good kinds made here with render's writers, and
# every bad case's error (no GL); the image descriptor against the GL render (headless EGL); the
# camera typed for a target.
add_executable(test_clip
  test_clip.cpp
  test_descriptor.cpp
  test_target_camera.cpp
)
target_compile_definitions(test_clip PRIVATE NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(test_clip PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_clip PRIVATE neatfx_clip GTest::gtest_main)
gtest_discover_tests(test_clip DISCOVERY_TIMEOUT 60)
