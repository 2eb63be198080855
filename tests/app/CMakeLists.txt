# The editor (src/app/): the pure parts (network-graph layout, words, panel commits, preferences,
# frame times), and the real window under Xvfb driven by xdotool (tests/app/test_editor.sh,
# test_editor_pins.sh; they fail when Xvfb, xdotool or jq is missing).
add_executable(test_app test_network_graph.cpp test_editor_logic.cpp test_history_tree.cpp test_folder_listing.cpp test_gallery_links.cpp)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR})  # tests/fx/minimal_effect.h
target_compile_options(test_app PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_app PRIVATE neatfx_app_core GTest::gtest_main)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60)

# Pixel statistics of the editor's screenshots.
add_executable(image_regions image_regions.cpp)
target_compile_options(image_regions PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(image_regions PRIVATE neatfx_render)

add_test(NAME app_editor_xvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor.sh $<TARGET_FILE:neatfx>
                 $<TARGET_FILE:image_regions> ${CMAKE_CURRENT_BINARY_DIR}/editor)
# Under ASan, LeakSanitizer's tracer crashes (signal 11) when a process that held a Mesa GLX
# context exits normally; the test kills the editor with SIGKILL anyway, but stays safe.
set_tests_properties(app_editor_xvfb PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# Evolve toward with real input: a star as the target, the nine entered, Ctrl+Z, a cancelled run.
add_test(NAME app_evolve_toward_xvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_evolve_toward.sh $<TARGET_FILE:neatfx>
                 $<TARGET_FILE:image_regions> ${CMAKE_CURRENT_BINARY_DIR}/toward)
set_tests_properties(app_evolve_toward_xvfb PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
# "Not this", a ranking and the slider with real input: rejected candidates are gone from the next
# nine, the slider runs between the two picked (test_editor_choices.sh).
add_test(NAME app_editor_choices_xvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_choices.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/editor_choices)
set_tests_properties(app_editor_choices_xvfb PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
# Pins: a motion frame set by a click is kept by every offspring (tests/app/test_editor_pins.sh).
add_test(NAME app_editor_pins
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_pins.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/pins)
set_tests_properties(app_editor_pins PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# Every slider and drag clamps a typed value (a source check: nothing built).
add_test(NAME app_sliders_clamp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sliders_clamp.sh ${PROJECT_SOURCE_DIR})

# Random real input in each class (tests/app/test_editor_monkey.sh; about 2 minutes).
add_test(NAME app_editor_monkey
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_monkey.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/monkey)
set_tests_properties(app_editor_monkey PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# GPU simulation in the editor: View > "Simulate on the graphics card" with real input; the nine
# stay lit on the GPU and back on the processor (tests/app/test_editor_gpu.sh).
add_test(NAME app_editor_gpu
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_gpu.sh $<TARGET_FILE:neatfx>
                 $<TARGET_FILE:image_regions> ${CMAKE_CURRENT_BINARY_DIR}/editor_gpu)
set_tests_properties(app_editor_gpu PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# Publish and Browse with real input against a gallery server the test starts (neatfx serve on a
# free loopback port): listed, opened as a seed, a candidate published as its branch
# (tests/app/test_editor_gallery.sh).
add_test(NAME app_editor_gallery
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_gallery.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/editor_gallery)
set_tests_properties(app_editor_gallery PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
