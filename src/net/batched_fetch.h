// What the batched evaluator's kernel prefetches while it computes a block (net/batched.cpp
// chooses, net/batched_simd.cpp fetches): `count` columns of `lanes` floats each.
#pragma once

#include <cstddef>

namespace neatfx::net {

struct Fetch {
    const float* const* cols = nullptr;
    size_t count = 0;
    size_t lanes = 0;
};

}  // namespace neatfx::net
