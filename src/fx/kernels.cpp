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

template <bool kSquash, bool kGravity>
void MotionT(float* HWY_RESTRICT vx, float* HWY_RESTRICT vy, float* HWY_RESTRICT vz,
             float* HWY_RESTRICT px, float* HWY_RESTRICT py, float* HWY_RESTRICT pz,
             const float* HWY_RESTRICT age, float max_speed, float st, float g, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        const auto ms = hn::Set(d, max_speed), step = hn::Set(d, st);
        const auto x = hn::Mul(Bound(d, hn::LoadU(d, vx + i), kSquash), ms);
        auto y = hn::Mul(Bound(d, hn::LoadU(d, vy + i), kSquash), ms);
        const auto z = hn::Mul(Bound(d, hn::LoadU(d, vz + i), kSquash), ms);
        hn::StoreU(hn::Add(hn::LoadU(d, px + i), hn::Mul(step, x)), d, px + i);
        auto y_pos = hn::Add(hn::LoadU(d, py + i), hn::Mul(step, y));
        hn::StoreU(hn::Add(hn::LoadU(d, pz + i), hn::Mul(step, z)), d, pz + i);
        if constexpr (kGravity) {
            const auto fall = hn::Mul(hn::Set(d, g), hn::LoadU(d, age + i));
            y = hn::Sub(y, fall);
            y_pos = hn::Sub(y_pos, hn::Mul(step, fall));
        }
        hn::StoreU(x, d, vx + i);
        hn::StoreU(y, d, vy + i);
        hn::StoreU(z, d, vz + i);
        hn::StoreU(y_pos, d, py + i);
    });
}

void Motion(float* vx, float* vy, float* vz, float* px, float* py, float* pz, const float* age,
            float max_speed, float st, float g, bool squash, size_t n) {
    if (squash) {
        if (g != 0.0f) MotionT<true, true>(vx, vy, vz, px, py, pz, age, max_speed, st, g, n);
        else MotionT<true, false>(vx, vy, vz, px, py, pz, age, max_speed, st, g, n);
    } else {
        if (g != 0.0f) MotionT<false, true>(vx, vy, vz, px, py, pz, age, max_speed, st, g, n);
        else MotionT<false, false>(vx, vy, vz, px, py, pz, age, max_speed, st, g, n);
    }
}

void Gravity(float* HWY_RESTRICT vy, float* HWY_RESTRICT py, const float* HWY_RESTRICT age,
             float g, float st, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        const auto fall = hn::Mul(hn::Set(d, g), hn::LoadU(d, age + i));
        hn::StoreU(hn::Sub(hn::LoadU(d, vy + i), fall), d, vy + i);
        hn::StoreU(hn::Sub(hn::LoadU(d, py + i), hn::Mul(hn::Set(d, st), fall)), d, py + i);
    });
}

void LifeFraction(const float* HWY_RESTRICT age, const float* HWY_RESTRICT ttl,
                  float* HWY_RESTRICT life, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        hn::StoreU(hn::Div(hn::LoadU(d, age + i), hn::LoadU(d, ttl + i)), d, life + i);
    });
}

/// The frame in fx/vec3.h's dot, cross and length formulas, lane by lane, in their order.
void FrameMove(float* HWY_RESTRICT vx, float* HWY_RESTRICT vy, float* HWY_RESTRICT vz,
               float* HWY_RESTRICT px, float* HWY_RESTRICT py, float* HWY_RESTRICT pz,
               const kernels::Frame& f, float st, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        using V = hn::Vec<decltype(d)>;
        const V ax = hn::Set(d, f.axis[0]), ay = hn::Set(d, f.axis[1]), az = hn::Set(d, f.axis[2]);
        const V tiny = hn::Set(d, 1e-6f), one = hn::Set(d, 1.0f);
        const auto length = [&](V x, V y, V z) {
            return hn::Sqrt(hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z)));
        };
        const V x = hn::LoadU(d, px + i), y = hn::LoadU(d, py + i), z = hn::LoadU(d, pz + i);
        const V along_p = hn::Add(hn::Add(hn::Mul(x, ax), hn::Mul(y, ay)), hn::Mul(z, az));
        const V rx = hn::Sub(x, hn::Mul(ax, along_p)), ry = hn::Sub(y, hn::Mul(ay, along_p)),
                rz = hn::Sub(z, hn::Mul(az, along_p));
        const V r = length(rx, ry, rz);
        const V inv_r = hn::Div(one, r);
        const auto off_axis = hn::Gt(r, tiny);
        const V ox = hn::IfThenElse(off_axis, hn::Mul(rx, inv_r), hn::Set(d, f.fallback[0]));
        const V oy = hn::IfThenElse(off_axis, hn::Mul(ry, inv_r), hn::Set(d, f.fallback[1]));
        const V oz = hn::IfThenElse(off_axis, hn::Mul(rz, inv_r), hn::Set(d, f.fallback[2]));
        const V wx = hn::Sub(hn::Mul(ay, oz), hn::Mul(az, oy));  // around = axis x out
        const V wy = hn::Sub(hn::Mul(az, ox), hn::Mul(ax, oz));
        const V wz = hn::Sub(hn::Mul(ax, oy), hn::Mul(ay, ox));
        V fx = ox, fy = oy, fz = oz;
        if (f.sphere) {
            const V dist = length(x, y, z);
            const V inv_d = hn::Div(one, dist);
            const auto off_centre = hn::Gt(dist, tiny);
            fx = hn::IfThenElse(off_centre, hn::Mul(x, inv_d), ax);
            fy = hn::IfThenElse(off_centre, hn::Mul(y, inv_d), ay);
            fz = hn::IfThenElse(off_centre, hn::Mul(z, inv_d), az);
        }
        const V first = hn::LoadU(d, vx + i), around = hn::LoadU(d, vz + i);
        const V along = f.plane ? hn::Zero(d) : hn::LoadU(d, vy + i);
        const auto world = [&](V fc, V ac, V wc) {
            return hn::Add(hn::Add(hn::Mul(fc, first), hn::Mul(ac, along)), hn::Mul(wc, around));
        };
        const V step = hn::Set(d, st);
        const V velocity_x = world(fx, ax, wx), velocity_z = world(fz, az, wz);
        hn::StoreU(velocity_x, d, vx + i);
        hn::StoreU(velocity_z, d, vz + i);
        hn::StoreU(hn::Add(x, hn::Mul(step, velocity_x)), d, px + i);
        hn::StoreU(hn::Add(z, hn::Mul(step, velocity_z)), d, pz + i);
        if (!f.plane) {
            const V velocity_y = world(fy, ay, wy);
            hn::StoreU(velocity_y, d, vy + i);
            hn::StoreU(hn::Add(y, hn::Mul(step, velocity_y)), d, py + i);
        }
    });
}

template <bool kSquash, bool kCurves>
void LookT(float* HWY_RESTRICT r, float* HWY_RESTRICT g, float* HWY_RESTRICT b,
           float* HWY_RESTRICT size, float* HWY_RESTRICT alpha, const float* HWY_RESTRICT life_raw,
           const kernels::Look& k, size_t n) {
    ForLanes(n, [&](auto d, size_t i) {
        using V = hn::Vec<decltype(d)>;
        const V one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
        const auto unit = [&](const float* c) {
            return hn::Mul(hn::Add(Bound(d, hn::LoadU(d, c), kSquash), one), half);
        };
        hn::StoreU(unit(r + i), d, r + i);
        hn::StoreU(unit(g + i), d, g + i);
        hn::StoreU(unit(b + i), d, b + i);
        const V base = hn::Set(d, k.base_size);
        V s = k.net_size ? hn::Mul(base, hn::Add(one, Bound(d, hn::LoadU(d, size + i), kSquash))) : base;
        V a = k.net_alpha ? unit(alpha + i) : one;
        if constexpr (kCurves) {
            const auto smooth = [&](V x) {
                return hn::Mul(hn::Mul(x, x), hn::Sub(hn::Set(d, 3.0f), hn::Mul(hn::Set(d, 2.0f), x)));
            };
            const V life = hn::Min(hn::Max(hn::LoadU(d, life_raw + i), hn::Zero(d)), one);
            const V fade_in = hn::Min(hn::Add(hn::Mul(life, hn::Set(d, k.in_scale)), hn::Set(d, k.in_bias)), one);
            const V fade_out = hn::Min(
                hn::Add(hn::Mul(hn::Sub(one, life), hn::Set(d, k.out_scale)), hn::Set(d, k.out_bias)), one);
            const V grow = hn::Add(hn::Set(d, k.grow0), hn::Mul(hn::Set(d, k.grow1), life));
            a = hn::Mul(a, hn::Mul(smooth(fade_in), smooth(fade_out)));
            s = hn::Mul(s, grow);
            hn::StoreU(a, d, alpha + i);
            hn::StoreU(s, d, size + i);
        } else {
            if (k.net_alpha) hn::StoreU(a, d, alpha + i);
            if (k.net_size) hn::StoreU(s, d, size + i);
        }
    });
}

void Look(float* r, float* g, float* b, float* size, float* alpha, const float* life_raw,
          const kernels::Look& k, size_t n) {
    if (k.squash) {
        if (k.curves) LookT<true, true>(r, g, b, size, alpha, life_raw, k, n);
        else LookT<true, false>(r, g, b, size, alpha, life_raw, k, n);
    } else {
        if (k.curves) LookT<false, true>(r, g, b, size, alpha, life_raw, k, n);
        else LookT<false, false>(r, g, b, size, alpha, life_raw, k, n);
    }
}

size_t Age(float* HWY_RESTRICT age, const float* HWY_RESTRICT ttl, float dt, uint32_t first,
           uint32_t* HWY_RESTRICT dead, size_t n) {
    size_t count = 0;
    ForLanes(n, [&](auto d, size_t i) {
        const hn::RebindToUnsigned<decltype(d)> du;
        const auto a = hn::Add(hn::LoadU(d, age + i), hn::Set(d, dt));
        hn::StoreU(a, d, age + i);
        const auto died = hn::Ge(a, hn::LoadU(d, ttl + i));
        if (hn::AllFalse(d, died)) return;
        // The dead's indices in order; writes only the lanes it lists.
        const auto index = hn::Iota(du, static_cast<uint32_t>(first + i));
        count += hn::CompressBlendedStore(index, hn::RebindMask(du, died), du, dead + count);
    });
    return count;
}

}  // namespace
}  // namespace neatfx::fx::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace neatfx::fx::kernels {

HWY_EXPORT(Distance3);
HWY_EXPORT(Velocity);
HWY_EXPORT(LifeFraction);
HWY_EXPORT(Motion);
HWY_EXPORT(Gravity);
HWY_EXPORT(FrameMove);
HWY_EXPORT(Look);
HWY_EXPORT(Age);

void distance3(const float* x, const float* y, const float* z, float tx, float ty, float tz,
               float* dist, size_t n) {
    HWY_DYNAMIC_DISPATCH(Distance3)(x, y, z, tx, ty, tz, dist, n);
}
void velocity(float* v, float* p, float max_speed, float st, bool squash, size_t n) {
    HWY_DYNAMIC_DISPATCH(Velocity)(v, p, max_speed, st, squash, n);
}
void life_fraction(const float* age, const float* ttl, float* life, size_t n) {
    HWY_DYNAMIC_DISPATCH(LifeFraction)(age, ttl, life, n);
}
void motion(float* vx, float* vy, float* vz, float* px, float* py, float* pz, const float* age,
            float max_speed, float st, float gravity, bool squash, size_t n) {
    HWY_DYNAMIC_DISPATCH(Motion)(vx, vy, vz, px, py, pz, age, max_speed, st, gravity, squash, n);
}
void gravity(float* vy, float* py, const float* age, float g, float st, size_t n) {
    HWY_DYNAMIC_DISPATCH(Gravity)(vy, py, age, g, st, n);
}
void frame(float* vx, float* vy, float* vz, float* px, float* py, float* pz, const Frame& f,
           float st, size_t n) {
    HWY_DYNAMIC_DISPATCH(FrameMove)(vx, vy, vz, px, py, pz, f, st, n);
}
void look(float* r, float* g, float* b, float* size, float* alpha, const float* life_raw,
          const Look& look, size_t n) {
    HWY_DYNAMIC_DISPATCH(Look)(r, g, b, size, alpha, life_raw, look, n);
}
size_t age(float* age, const float* ttl, float dt, uint32_t first, uint32_t* dead, size_t n) {
    return HWY_DYNAMIC_DISPATCH(Age)(age, ttl, dt, first, dead, n);
}

}  // namespace neatfx::fx::kernels
#endif  // HWY_ONCE
