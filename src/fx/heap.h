// The process's heap policy for the simulation's allocation pattern: every behaviour descriptor
// (and every System) allocates and frees a few hundred KiB of columns and scratch, which glibc's
// default would hand back to the system and fault in again each time.
#pragma once

#include <cstddef>

namespace neatfx::fx {

/// glibc's default top-of-heap trim threshold (M_TRIM_THRESHOLD) and top pad (M_TOP_PAD), bytes.
inline constexpr size_t kDefaultHeapTrim = 128 * 1024;
/// What keep_freed_heap keeps, bytes.
inline constexpr size_t kKeptHeap = size_t{64} << 20;

/// Keeps up to `bytes` of freed memory at the top of the heap for reuse instead of giving it back
/// (glibc's M_TRIM_THRESHOLD; M_TOP_PAD grows it in 4 MiB steps, or glibc's 128 KiB for a `bytes`
/// no larger than the default). Once set, glibc no longer adapts the threshold itself. A
/// whole-process setting: the programs call it once at start (the CLI and editor, the
/// benchmarks); a library never does.
void keep_freed_heap(size_t bytes = kKeptHeap);

}  // namespace neatfx::fx
