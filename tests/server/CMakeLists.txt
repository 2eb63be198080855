# The gallery server's tests: the API, hostile requests and the load run over loopback (in-process server),
# and the kill -9 crash test against the neatfx binary.
add_executable(test_server server_fixture.cpp test_api.cpp test_backlog.cpp test_client_address.cpp test_client_cap.cpp test_hostile.cpp test_load.cpp
                           test_read_cache.cpp)
target_compile_options(test_server PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_server PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_server PRIVATE neatfx_server PkgConfig::HTTPLIB PkgConfig::SQLITE3 GTest::gtest_main)
gtest_discover_tests(test_server DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(test_server_crash server_fixture.cpp test_crash.cpp)
target_compile_options(test_server_crash PRIVATE ${NEATFX_WARNINGS})
target_include_directories(test_server_crash PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_server_crash PRIVATE neatfx_server PkgConfig::HTTPLIB PkgConfig::SQLITE3 GTest::gtest_main)
add_test(NAME server_kill9 COMMAND test_server_crash)
set_tests_properties(server_kill9 PROPERTIES TIMEOUT 180 ENVIRONMENT NEATFX_BIN=$<TARGET_FILE:neatfx>)

add_test(NAME server_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_serve_cli.sh $<TARGET_FILE:neatfx>
                                 ${CMAKE_CURRENT_BINARY_DIR}/serve_cli)
set_tests_properties(server_cli PROPERTIES TIMEOUT 60)
