// Private to fx/system*.cpp: the per-thread scratch of the chunk pass.
#pragma once

#include <array>
#include <vector>

#include "fx/system.h"

namespace neatfx::fx {

/// Computed input columns of one chunk (distance, age fraction, time), chunk-sized, and the
/// chunk's state-column pointers; allocated once per thread, then reused.
struct System::ThreadScratch {
    std::array<std::vector<float>, 3> cols;
    std::vector<float*> state;
};

}  // namespace neatfx::fx
