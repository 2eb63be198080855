// Scalar and span forms of the activation functions, dispatched at run time to the best Highway
// target of this CPU (HWY_DYNAMIC_DISPATCH). The scalar form runs the vector code of
// net/activation-inl.h on a one-lane vector, so it is bit-identical to the batched evaluator.
#include "net/activation.h"

#include <cstddef>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "net/activation.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "net/activation-inl.h"

HWY_BEFORE_NAMESPACE();
namespace neatfx::net::HWY_NAMESPACE {
namespace {

/// One value through a one-lane vector of this target.
float ActivateOne(neat::Activation a, float x) {
    const hn::CappedTag<float, 1> d1;
    return hn::GetLane(Activate(d1, a, hn::Set(d1, x)));
}

/// Full vectors, then the remainder one lane at a time (same maths per lane).
void ActivateSpan(neat::Activation a, const float* in, float* out, size_t n) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    size_t i = 0;
    for (; i + N <= n; i += N) hn::StoreU(Activate(d, a, hn::LoadU(d, in + i)), d, out + i);
    for (; i < n; ++i) out[i] = ActivateOne(a, in[i]);
}

}  // namespace
}  // namespace neatfx::net::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace neatfx::net {

HWY_EXPORT(ActivateOne);
HWY_EXPORT(ActivateSpan);

float activate(neat::Activation a, float x) { return HWY_DYNAMIC_DISPATCH(ActivateOne)(a, x); }

void activate_span(neat::Activation a, std::span<const float> in, std::span<float> out) {
    const size_t n = std::min(in.size(), out.size());
    HWY_DYNAMIC_DISPATCH(ActivateSpan)(a, in.data(), out.data(), n);
}

}  // namespace neatfx::net
#endif  // HWY_ONCE
