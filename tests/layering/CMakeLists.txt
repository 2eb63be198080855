# The layering check: every project #include in src/, include/, bench/ and examples/ against the
# table of layers in check_layers.sh (a source check: the same in every build, nothing built).
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
