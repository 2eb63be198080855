# The gallery store's tests: one suite over SQLite and PostgreSQL. One ctest for the whole
# binary, so the PostgreSQL cluster (initdb + pg_ctl) starts once.
file(GLOB NEATFX_PG_INITDB /usr/lib/postgresql/*/bin/initdb)
if(NOT NEATFX_PG_INITDB)
  message(FATAL_ERROR "PostgreSQL's initdb not found in /usr/lib/postgresql/*/bin (scripts/setup installs postgresql)")
endif()
list(GET NEATFX_PG_INITDB -1 pg_initdb)
get_filename_component(NEATFX_PG_BINDIR ${pg_initdb} DIRECTORY CACHE)

add_library(neatfx_pg_cluster STATIC pg_cluster.cpp)
target_compile_definitions(neatfx_pg_cluster PRIVATE NEATFX_PG_BINDIR="${NEATFX_PG_BINDIR}")
target_include_directories(neatfx_pg_cluster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(neatfx_pg_cluster PUBLIC PkgConfig::PQXX GTest::gtest)

add_executable(test_gallery test_pool.cpp test_store.cpp)
target_compile_options(test_gallery PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(test_gallery PRIVATE neatfx_gallery neatfx_pg_cluster GTest::gtest_main)
add_test(NAME gallery_store COMMAND test_gallery)
set_tests_properties(gallery_store PROPERTIES TIMEOUT 300)
