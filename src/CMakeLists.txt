# The core library: neat/ net/ (and later fx/ io/). No OpenGL, no windowing, deterministic.
add_library(neatfx_core STATIC)
target_include_directories(neatfx_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(neatfx_core PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_core PUBLIC hwy::hwy hwy::hwy_contrib Threads::Threads)

add_subdirectory(neat)
add_subdirectory(net)
add_subdirectory(fx)
add_subdirectory(io)
add_subdirectory(experiments)
add_subdirectory(iec)
add_subdirectory(cli)
add_subdirectory(capi)
