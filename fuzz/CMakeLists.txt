# libFuzzer targets (clang only), built by the `sanitize` preset with ASan + UBSan. Each runs
# as a ctest test for a bounded time on the seed corpus kept in fuzz/corpus/<target>/; new
# inputs go to a scratch folder in the build tree, so the committed corpus only changes on
# purpose (add crash inputs there as regression tests).
set(NEATFX_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzzer runs under ctest")

function(neatfx_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${NEATFX_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE neatfx_core)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${ARGV1})
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_${name})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   sh -c "mkdir -p '${scratch}' && exec '$<TARGET_FILE:${name}>' -max_total_time=${NEATFX_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -max_len=131072 '${scratch}' '${corpus}'")
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
endfunction()

neatfx_fuzzer(fuzz_genome_json genome_json)
neatfx_fuzzer(fuzz_effect_file effect_file)
neatfx_fuzzer(fuzz_session_file session_file)
target_link_libraries(fuzz_session_file PRIVATE neatfx_iec)
neatfx_fuzzer(fuzz_upload upload)
target_link_libraries(fuzz_upload PRIVATE neatfx_gallery)
