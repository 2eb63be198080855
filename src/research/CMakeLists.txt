# research/: what proves and measures the core but never ships in a game: the XOR experiment
# (over search/'s NEAT population loop), the per-sample graph-walk evaluator and benchmark
# support. Linked by the CLI, the tests and the benchmarks; never by the C API (tests/capi/).
add_library(neatfx_research STATIC
  graph_walk.cpp
  straight_line.cpp
  evolve.cpp
  targets.cpp
  variety.cpp
  xor.cpp
)
target_compile_options(neatfx_research PRIVATE ${NEATFX_WARNINGS})
# As in the core: no fused multiply-adds (the graph walk is compared bit for bit with the
# reference evaluator, and the XOR figures stay what they were).
target_compile_options(neatfx_research PRIVATE -ffp-contract=off)
target_link_libraries(neatfx_research PUBLIC neatfx_search)
