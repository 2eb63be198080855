# The C API: unit tests through the public header only (linked to the shared library, as a game
# links it), the headless_c example run as a test, and an install + find_package consumer build.
add_executable(test_capi test_capi.cpp)
target_compile_options(test_capi PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_capi PRIVATE neatfx::neatfx GTest::gtest_main Threads::Threads)
target_compile_definitions(test_capi PRIVATE NEATFX_BINARY="$<TARGET_FILE:neatfx>")
add_dependencies(test_capi neatfx)  # compared with the CLI's children
gtest_discover_tests(test_capi DISCOVERY_TIMEOUT 60)

# The breeder compared with the editor's session: the shared library (only nfx_* exported, so its
# copy of the core stays inside it) and iec::Session from the tree.
add_executable(test_capi_breeder test_breeder.cpp)
target_compile_options(test_capi_breeder PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_capi_breeder PRIVATE neatfx::neatfx neatfx_iec GTest::gtest_main Threads::Threads)
gtest_discover_tests(test_capi_breeder DISCOVERY_TIMEOUT 60)

# The plain-C example: 120 frames of a random generic effect; a count > 0 at every report.
add_test(NAME capi.headless_c COMMAND headless_c)
set_tests_properties(capi.headless_c PROPERTIES
  PASS_REGULAR_EXPRESSION "frame 120: t = 2\\.000 s, [1-9][0-9]* particles.*final: [1-9][0-9]* particles"
  FAIL_REGULAR_EXPRESSION "cannot|error")

# nm over both libraries: libneatfx.so exports only nfx_*, and neither holds research code. Also
# in the sanitizer build (llvm-nm; the .so is linked without --no-undefined there): the same holds.
add_test(NAME capi.runtime_symbols
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_symbols.sh
                 $<TARGET_FILE:neatfx_c_shared> $<TARGET_FILE:neatfx_c> ${CMAKE_NM})

# cmake --install into a temporary prefix, then configure + build + run examples/headless_c as a
# standalone project with find_package(neatfx), once against libneatfx.so, once libneatfx.a.
# Not in sanitizer/fuzz builds: the consumer is built without their runtimes.
if(NOT NEATFX_SANITIZE AND NOT NEATFX_FUZZ)
  add_test(NAME capi.install_find_package
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/examples/headless_c
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
      -DGENERATOR=${CMAKE_GENERATOR}
      -DC_COMPILER=${CMAKE_C_COMPILER}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
  set_tests_properties(capi.install_find_package PROPERTIES TIMEOUT 300)
endif()
