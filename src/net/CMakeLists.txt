target_sources(neatfx_core PRIVATE
  activation.cpp
  batched.cpp
  batched_simd.cpp
  program.cpp
  reference.cpp
  thread_pool.cpp
)
# The evaluators promise bit-identical results between the scalar and the SIMD forms: no
# contraction of a*b+c into fused multiply-adds behind our back (GCC contracts by default in
# C++, also across Highway's per-target code). Stricter IEEE, the opposite of -ffast-math.
target_compile_options(neatfx_core PRIVATE -ffp-contract=off)
