// The heap policy (fx/heap.h).
#include "fx/heap.h"

#include <malloc.h>

#include <algorithm>
#include <climits>

namespace neatfx::fx {

void keep_freed_heap(size_t bytes) {
    const int kept = static_cast<int>(std::min<size_t>(bytes, INT_MAX));
    mallopt(M_TRIM_THRESHOLD, kept);
    mallopt(M_TOP_PAD, bytes > kDefaultHeapTrim ? 4 << 20 : static_cast<int>(kDefaultHeapTrim));
}

}  // namespace neatfx::fx
