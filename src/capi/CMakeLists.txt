# The game runtime: the C API of include/neatfx/neatfx.h over the core, as
#   neatfx_c        -> libneatfx.a   (exported as neatfx::neatfx_static; holds the core's objects)
#   neatfx_c_shared -> libneatfx.so  (exported as neatfx::neatfx; the core linked in, only nfx_*
#                                      symbols exported)
# plus install rules and a CMake package, so a game does find_package(neatfx) and links
# neatfx::neatfx. Both depend on nothing but the standard library, Highway and threads
# (nlohmann-json is header-only and used privately).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The shared library links the static core into itself: the core must be position-independent.
set_target_properties(neatfx_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(neatfx_c_public_include
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# --- static: the C API plus every object of the core in one archive ---
add_library(neatfx_c STATIC neatfx_c.cpp breeder.cpp $<TARGET_OBJECTS:neatfx_core>)
target_include_directories(neatfx_c PUBLIC ${neatfx_c_public_include}
                                    PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(neatfx_c PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_c
  PUBLIC hwy::hwy hwy::hwy_contrib Threads::Threads
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(neatfx_c PROPERTIES OUTPUT_NAME neatfx EXPORT_NAME neatfx_static)

# --- shared: C++ symbols hidden (-fvisibility=hidden for this file, a version script for the
# core's objects), only the NFX_API functions exported ---
add_library(neatfx_c_shared SHARED neatfx_c.cpp breeder.cpp)
target_include_directories(neatfx_c_shared PUBLIC ${neatfx_c_public_include}
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(neatfx_c_shared PRIVATE ${NEATFX_WARNINGS})
target_compile_definitions(neatfx_c_shared PRIVATE NFX_BUILDING INTERFACE NFX_SHARED)
target_link_libraries(neatfx_c_shared PRIVATE neatfx_core)
target_link_options(neatfx_c_shared PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/neatfx.map")
if(NOT NEATFX_SANITIZE AND NOT NEATFX_FUZZ AND NOT NEATFX_TSAN)
  # Every symbol resolved at link time (sanitizer runtimes are resolved by the executable).
  target_link_options(neatfx_c_shared PRIVATE "LINKER:--no-undefined")
endif()
set_target_properties(neatfx_c_shared PROPERTIES
  OUTPUT_NAME neatfx EXPORT_NAME neatfx
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/neatfx.map)

# In-tree users (examples, tests) spell the targets as an installed game does.
add_library(neatfx::neatfx ALIAS neatfx_c_shared)
add_library(neatfx::neatfx_static ALIAS neatfx_c)

# --- install + package config ---
install(TARGETS neatfx_c neatfx_c_shared EXPORT neatfxTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/neatfx/neatfx.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/neatfx)
set(neatfx_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/neatfx)
install(EXPORT neatfxTargets NAMESPACE neatfx:: DESTINATION ${neatfx_cmake_dir})
configure_package_config_file(neatfxConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/neatfxConfig.cmake INSTALL_DESTINATION ${neatfx_cmake_dir})
# 0.x: only the same minor version is compatible (the ABI may change between minors before 1.0).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/neatfxConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/neatfxConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/neatfxConfigVersion.cmake
  DESTINATION ${neatfx_cmake_dir})
