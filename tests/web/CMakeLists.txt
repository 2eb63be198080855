# The gallery's pages (src/web/): their HTML in gtest (escaping, lineage, children, ids), and the
# live WebGL 2 preview in headless Chromium (test_preview.sh: check_preview.mjs on the pages of
# `neatfx export webgl` for every class and on a gallery effect page, and the match with `neatfx
# render`), and the gallery served end to end (test_gallery_server.sh).
add_executable(test_web test_pages.cpp)
target_compile_options(test_web PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_web PRIVATE ${PROJECT_SOURCE_DIR})  # tests/fx/minimal_effect.h
target_compile_definitions(test_web PRIVATE NEATFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(test_web PRIVATE neatfx_web GTest::gtest_main)
gtest_discover_tests(test_web DISCOVERY_TIMEOUT 60)

add_executable(web_page_fixture web_page_fixture.cpp)
target_compile_options(web_page_fixture PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(web_page_fixture PRIVATE neatfx_web)

# Release pass only, like the Godot 4 check (tests/export): Chromium is not built with the
# sanitizers, and the picture does not change under them.
if(NOT NEATFX_SANITIZE)
  add_test(NAME web_preview_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_preview.sh $<TARGET_FILE:neatfx> $<TARGET_FILE:web_page_fixture>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/preview)
  set_tests_properties(web_preview_chromium PROPERTIES TIMEOUT 600)
  # The gallery end to end: neatfx serve, two publishes, the branch's page in Chromium.
  add_test(NAME web_gallery_server
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_gallery_server.sh $<TARGET_FILE:neatfx> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/gallery_server)
  set_tests_properties(web_gallery_server PROPERTIES TIMEOUT 240)
endif()
