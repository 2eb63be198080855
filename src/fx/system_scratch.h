// Private to fx/system*.cpp: the per-thread scratch of the chunk pass.
#pragma once

#include <array>
#include <vector>

#include "fx/system.h"

namespace neatfx::fx {

/// Computed columns of one chunk (distance, life fraction, time, the owners' ages per element),
/// chunk-sized, and the chunk's state-column pointers; allocated once per thread, then reused.
struct System::ThreadScratch {
    std::array<std::vector<float>, 4> cols;
    std::vector<float*> state;
};

}  // namespace neatfx::fx
