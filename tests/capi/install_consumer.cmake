# ctest script (cmake -P): installs the neatfx build into a fresh prefix and builds a game-like
# consumer (examples/headless_c standalone) with find_package(neatfx), shared and static, and
# runs it. Inputs: BUILD_DIR, CONSUMER_SOURCE, WORK_DIR, GENERATOR, C_COMPILER, CXX_COMPILER.
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(path include/neatfx/neatfx.h lib/cmake/neatfx/neatfxConfig.cmake
             lib/cmake/neatfx/neatfxConfigVersion.cmake lib/cmake/neatfx/neatfxTargets.cmake)
  if(NOT EXISTS ${prefix}/${path})
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endforeach()
file(GLOB shared_libs ${prefix}/lib*/libneatfx.so*)
file(GLOB static_libs ${prefix}/lib*/libneatfx.a)
if(NOT shared_libs OR NOT static_libs)
  message(FATAL_ERROR "libneatfx.so / libneatfx.a not installed under ${prefix}")
endif()

foreach(kind shared static)
  if(kind STREQUAL "static")
    set(static ON)
  else()
    set(static OFF)
  endif()
  set(build ${WORK_DIR}/consumer-${kind})
  run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${build} -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${C_COMPILER}
      -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DNEATFX_STATIC=${static} -DCMAKE_BUILD_TYPE=Release)
  run(${CMAKE_COMMAND} --build ${build})
  run(${build}/headless_c)
  if(NOT last_output MATCHES "final: [1-9][0-9]* particles")
    message(FATAL_ERROR "${kind} consumer printed no particles:\n${last_output}")
  endif()
  message(STATUS "${kind} consumer ok:\n${last_output}")
endforeach()
