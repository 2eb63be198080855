# Command-line tests: run the built neatfx binary as a user would.
add_test(NAME cli_effect_files
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_effect_files.sh $<TARGET_FILE:neatfx>
                 ${CMAKE_CURRENT_BINARY_DIR}/effect_files)
set_tests_properties(cli_effect_files PROPERTIES TIMEOUT 120)
add_test(NAME cli_evolve_to
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_evolve_to.sh $<TARGET_FILE:neatfx>
                 ${PROJECT_SOURCE_DIR}/bench/targets/campfire.neatfx ${CMAKE_CURRENT_BINARY_DIR}/evolve_to)
set_tests_properties(cli_evolve_to PROPERTIES TIMEOUT 120)
