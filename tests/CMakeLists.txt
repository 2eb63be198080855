include(GoogleTest)
add_subdirectory(neat)
add_subdirectory(net)
add_subdirectory(io)
