# search/: the product's optimizers over the core: NEAT's population and speciation, and the
# search toward a target effect (also on a thread of its own, for the editor). Linked by the CLI,
# the session, research (XOR) and the tests; not by the game runtime (libneatfx holds the core
# only: tests/capi/check_runtime_symbols.sh).
add_library(neatfx_search STATIC
  species.cpp
  population.cpp
  target_search.cpp
  background.cpp
)
target_compile_options(neatfx_search PRIVATE ${NEATFX_WARNINGS})
# As in the core: no fused multiply-adds, so the XOR figures and every search result are the
# same with every compiler that honours it.
target_compile_options(neatfx_search PRIVATE -ffp-contract=off)
target_link_libraries(neatfx_search PUBLIC neatfx_core)
