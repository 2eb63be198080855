# hello_game: a GLFW + OpenGL 3.3 window drawing an effect through the C API (not run in tests:
# CI has no display). Skipped, with a message, where GLFW 3 or libepoxy are missing.
find_package(glfw3 3.3 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(EPOXY QUIET IMPORTED_TARGET epoxy)
endif()
if(NOT glfw3_FOUND OR NOT EPOXY_FOUND)
  message(STATUS "hello_game: skipped (needs GLFW 3.3 and libepoxy: libglfw3-dev libepoxy-dev)")
  return()
endif()

add_executable(hello_game main.cpp)
target_compile_options(hello_game PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(hello_game PRIVATE neatfx::neatfx glfw PkgConfig::EPOXY)
