# The shader generator (src/shader/): golden text per back end and of the Godot 4 draw passes
# (golden/, refreshed on purpose with NEATFX_UPDATE_GOLDENS=1 build/tests/shader/test_shader), and
# compile tests of what `neatfx export` writes: GLSL with glslangValidator, HLSL with its HLSL
# front end (Debian glslang-tools).
add_executable(test_shader test_shader.cpp)
target_include_directories(test_shader PRIVATE ${PROJECT_SOURCE_DIR})  # tests/fx/minimal_effect.h
target_compile_options(test_shader PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(test_shader PRIVATE NEATFX_SHADER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_shader PRIVATE neatfx_shader neatfx_core GTest::gtest_main)
gtest_discover_tests(test_shader DISCOVERY_TIMEOUT 60)

add_test(NAME shader_compile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_shader_compile.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/compile)
set_tests_properties(shader_compile PROPERTIES TIMEOUT 120)
