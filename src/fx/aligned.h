// A std::vector allocator that aligns to a cache line (64 bytes), so the columns' chunks, whose
// sizes are multiples of 16 floats, never share a cache line between two threads.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace neatfx::fx {

template <class T>
struct CacheAlignedAllocator {
    using value_type = T;
    static constexpr std::align_val_t kAlign{64};

    CacheAlignedAllocator() = default;
    template <class U>
    CacheAlignedAllocator(const CacheAlignedAllocator<U>&) {}

    T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
    void deallocate(T* p, size_t) { ::operator delete(p, kAlign); }

    template <class U>
    bool operator==(const CacheAlignedAllocator<U>&) const { return true; }
};

/// A vector whose data starts on a cache line.
template <class T>
using AlignedVector = std::vector<T, CacheAlignedAllocator<T>>;

}  // namespace neatfx::fx
