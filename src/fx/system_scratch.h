// Private to fx/system*.cpp: the per-thread scratch of the chunk pass.
#pragma once

#include <array>
#include <vector>

#include "fx/system.h"

namespace neatfx::fx {

/// Computed columns of one chunk (distance, life fraction, time, the owners' ages per element),
/// chunk-sized, the chunk's state-column pointers and the next chunk's columns (prefetched during
/// the network); allocated once per thread, then reused.
struct System::ThreadScratch {
    std::array<std::vector<float>, 4> cols;
    std::vector<float*> state;
    std::vector<const float*> next;
};

}  // namespace neatfx::fx
