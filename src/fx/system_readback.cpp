// Read-back for renderers and the C API (the elements; a trail's points from its ring) and the
// state hash. The beam's curves and the plane's corners are read back in their class files.
#include <algorithm>
#include <array>
#include <cstring>

#include "fx/system.h"

namespace neatfx::fx {

ElementView System::elements() const {
    const size_t n = element_count();
    auto span = [&](Col c) { return std::span<const float>(cols_[c].data(), n); };
    return {span(Px), span(Py), span(Pz), span(Vx), span(Vy), span(Vz), span(R),
            span(G),  span(B),  span(Size), span(Alpha), span(Rnd)};
}

size_t System::trail_count(size_t particle) const {
    return info_->trails ? trail_.count(particle, steps_) : 0;
}

TrailPoint System::trail_point(size_t particle, size_t k) const { return trail_.point(particle, k, steps_); }

namespace {

struct Fnv {
    uint64_t h = 0xcbf29ce484222325ull;
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    }
    template <class T>
    void value(const T& v) { bytes(&v, sizeof v); }
    template <class V>
    void range(const V& v, size_t n) { bytes(v.data(), n * sizeof(typename V::value_type)); }
};

}  // namespace

uint64_t System::state_hash() const {
    Fnv f;
    f.value(count_);
    f.value(steps_);
    f.value(time_);
    f.value(accumulator_);
    f.value(emission_.accumulator);
    f.value(emission_.next_burst);
    f.value(position_);
    f.value(rng_.s);
    const size_t n = element_count();
    for (const auto& c : cols_) f.range(c, n);
    for (const auto& c : state_) f.range(c, n);
    f.range(age_, count_);
    f.range(ttl_, count_);
    if (info_->trails) trail_.hash(f, count_);
    return f.h;
}

}  // namespace neatfx::fx
