# Examples of the game runtime (the C API): both link neatfx::neatfx exactly as a game would.
add_subdirectory(headless_c)
add_subdirectory(hello_game)
