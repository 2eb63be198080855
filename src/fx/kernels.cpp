// SIMD loops of the chunk pass, once per Highway target (foreach_target.h), chosen at run time.
#include "fx/kernels.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fx/kernels.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "net/activation-inl.h"

HWY_BEFORE_NAMESPACE();
namespace neatfx::fx::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

template <class D>
HWY_INLINE hn::Vec<D> SquashTanh(D d, hn::Vec<D> x) {
    return net::HWY_NAMESPACE::ActivateT<neat::Activation::Tanh>(d, x);
}

/// f(x): tanh(x) when `squash`, else x clamped to [-1, 1] (NaN -> 0 either way).
template <class D>
HWY_INLINE hn::Vec<D> Bound(D d, hn::Vec<D> x, bool squash) {
    if (squash) return SquashTanh(d, x);
    const auto finite = hn::IfThenElseZero(hn::Eq(x, x), x);
    return hn::Min(hn::Max(finite, hn::Set(d, -1.0f)), hn::Set(d, 1.0f));
}

/// Calls body(d, i) over full vectors of `d`, then over one-lane vectors for the remainder.
template <class Body>
HWY_INLINE void ForLanes(size_t n, const Body& body) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    size_t i = 0;
    for (; i + N <= n; i += N) body(d, i);
    const hn::CappedTag<float, 1> d1;
    for (; i < n; ++i) body(d1, i);
}

void Distance3(const float* HWY_RESTRICT x, const float* HWY_RESTRICT y,
               const float* HWY_RESTRICT z, float tx, float ty, float tz, float* HWY_RESTRICT dist,
               size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        const auto dx = hn::Sub(hn::LoadU(d, x + i), hn::Set(d, tx));
        const auto dy = hn::Sub(hn::LoadU(d, y + i), hn::Set(d, ty));
        const auto dz = hn::Sub(hn::LoadU(d, z + i), hn::Set(d, tz));
        const auto s = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
        hn::StoreU(hn::Sqrt(s), d, dist + i);
    });
}

void Velocity(float* HWY_RESTRICT v, float* HWY_RESTRICT p, float max_speed, float st, bool squash,
              size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        const auto vel = hn::Mul(Bound(d, hn::LoadU(d, v + i), squash), hn::Set(d, max_speed));
        hn::StoreU(vel, d, v + i);
        hn::StoreU(hn::Add(hn::LoadU(d, p + i), hn::Mul(hn::Set(d, st), vel)), d, p + i);
    });
}

void Unit(float* HWY_RESTRICT c, bool squash, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        const auto t = hn::Add(Bound(d, hn::LoadU(d, c + i), squash), hn::Set(d, 1.0f));
        hn::StoreU(hn::Mul(t, hn::Set(d, 0.5f)), d, c + i);
    });
}

void Size(float* HWY_RESTRICT s, float base, bool squash, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        const auto t = hn::Add(hn::Set(d, 1.0f), Bound(d, hn::LoadU(d, s + i), squash));
        hn::StoreU(hn::Mul(hn::Set(d, base), t), d, s + i);
    });
}

size_t Age(float* HWY_RESTRICT age, const float* HWY_RESTRICT ttl, float dt, size_t n) {
    size_t dead = 0;
    ForLanes(n, [&](auto d, size_t i) {
        const auto a = hn::Add(hn::LoadU(d, age + i), hn::Set(d, dt));
        hn::StoreU(a, d, age + i);
        dead += hn::CountTrue(d, hn::Ge(a, hn::LoadU(d, ttl + i)));
    });
    return dead;
}

}  // namespace
}  // namespace neatfx::fx::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace neatfx::fx::kernels {

HWY_EXPORT(Distance3);
HWY_EXPORT(Velocity);
HWY_EXPORT(Unit);
HWY_EXPORT(Size);
HWY_EXPORT(Age);

void distance3(const float* x, const float* y, const float* z, float tx, float ty, float tz,
               float* dist, size_t n) {
    HWY_DYNAMIC_DISPATCH(Distance3)(x, y, z, tx, ty, tz, dist, n);
}
void velocity(float* v, float* p, float max_speed, float st, bool squash, size_t n) {
    HWY_DYNAMIC_DISPATCH(Velocity)(v, p, max_speed, st, squash, n);
}
void unit(float* c, bool squash, size_t n) { HWY_DYNAMIC_DISPATCH(Unit)(c, squash, n); }
void size(float* s, float base, bool squash, size_t n) { HWY_DYNAMIC_DISPATCH(Size)(s, base, squash, n); }
size_t age(float* age, const float* ttl, float dt, size_t n) {
    return HWY_DYNAMIC_DISPATCH(Age)(age, ttl, dt, n);
}

}  // namespace neatfx::fx::kernels
#endif  // HWY_ONCE
