// Vector form of the activation functions (net/activation.h), per Highway target; include after
// hwy/highway.h from a file that may use foreach_target.h. Every op is lane-wise, which is what
// lets the one-lane scalar form agree exactly.

// Per-target include guard (the Highway idiom: the guard toggles once per target).
#if defined(NEATFX_NET_ACTIVATION_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef NEATFX_NET_ACTIVATION_INL_H_
#undef NEATFX_NET_ACTIVATION_INL_H_
#else
#define NEATFX_NET_ACTIVATION_INL_H_
#endif

#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "neat/activation.h"
#include "net/activation.h"

HWY_BEFORE_NAMESPACE();
namespace neatfx::net::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// NaN -> 0, then clamp to [-64, 64] (kInputLimit).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V SanitizeInput(D d, V x) {
    x = hn::IfThenElseZero(hn::Eq(x, x), x);
    return hn::Min(hn::Max(x, hn::Set(d, -64.0f)), hn::Set(d, 64.0f));
}

/// tanh(x) for x without NaN: the odd rational approximation x P(x^2) / Q(x^2), deg P = 6,
/// deg Q = 3 (coefficients: our Sanathanan-Koerner least-squares fit of the relative error on
/// (0, 9.1], scripts/fit_tanh_rational.py; exact-arithmetic error 7e-8, in float at most
/// 4e-7 absolute), on x clamped to +-9.1 (float tanh is 1 from 9.01 on; the approximation
/// evaluates to exactly 1 at 9.1 with FMA and without), the result clamped to [-1, 1]
/// (rounding overshoots by an ulp or two near saturation): bounded, and saturating exactly on
/// every target. 20 operations and one division, against ~45 for contrib's Tanh
/// (expm1 + division), whose error bound (4 ulp) is about the same.
/// kClamp = false leaves out the clamp of x, for x known to be within +-kTanhClamp already.
template <bool kClamp = true, class D, class V = hn::Vec<D>>
HWY_INLINE V TanhRational(D d, V x) {
    const V one = hn::Set(d, 1.0f);
    if constexpr (kClamp) {
        const V c = hn::Set(d, kTanhClamp);  // r(9.1f) == 1 exactly, with FMA and without
        x = hn::Min(hn::Max(x, hn::Neg(c)), c);
    }
    const V u = hn::Mul(x, x);
    V p = hn::MulAdd(u, hn::Set(d, kTanhP[0]), hn::Set(d, kTanhP[1]));
    for (int k = 2; k < 6; ++k) p = hn::MulAdd(u, p, hn::Set(d, kTanhP[k]));
    V q = hn::MulAdd(u, hn::Set(d, kTanhQ[0]), hn::Set(d, kTanhQ[1]));
    for (int k = 2; k < 4; ++k) q = hn::MulAdd(u, q, hn::Set(d, kTanhQ[k]));
    const V t = hn::Div(hn::Mul(x, p), q);
    return hn::Min(hn::Max(t, hn::Neg(one)), one);
}

/// Activation `A` applied to an already sanitized vector (|x| <= 64, no NaN).
template <neat::Activation A, class D, class V = hn::Vec<D>>
HWY_INLINE V ActivateSanitized(D d, V x) {
    using neat::Activation;
    if constexpr (A == Activation::BipolarSigmoid) {
        return TanhRational(d, hn::Mul(x, hn::Set(d, 0.5f * 4.9f)));  // == 2/(1+e^{-4.9x}) - 1
    } else if constexpr (A == Activation::Tanh) {
        return TanhRational(d, x);
    } else if constexpr (A == Activation::Sine) {
        return hn::Sin(d, x);
    } else if constexpr (A == Activation::Cosine) {
        return hn::Cos(d, x);
    } else if constexpr (A == Activation::Tangent) {
        const V t = hn::Div(hn::Sin(d, x), hn::Cos(d, x));  // cos never 0 in float here
        return hn::Min(hn::Max(t, hn::Set(d, -4.0f)), hn::Set(d, 4.0f));
    } else if constexpr (A == Activation::Ramp) {
        return hn::Min(hn::Max(x, hn::Set(d, -1.0f)), hn::Set(d, 1.0f));
    } else if constexpr (A == Activation::Step) {
        return hn::IfThenElse(hn::Lt(x, hn::Zero(d)), hn::Set(d, -1.0f), hn::Set(d, 1.0f));
    } else if constexpr (A == Activation::Gaussian) {
        // exp(-x^2) for x^2 up to 4096: contrib Exp returns 0 below -104, as it should.
        const V e = hn::Exp(d, hn::Neg(hn::Mul(x, x)));
        return hn::Sub(hn::Add(e, e), hn::Set(d, 1.0f));
    } else if constexpr (A == Activation::Abs) {
        return hn::Abs(x);
    } else if constexpr (A == Activation::Identity) {
        return x;
    } else {
        static_assert(A == Activation::Sigmoid);
        const V t = TanhRational(d, hn::Mul(x, hn::Set(d, 0.5f * 4.9f)));  // 1/(1+e^{-4.9x})
        return hn::Mul(hn::Add(t, hn::Set(d, 1.0f)), hn::Set(d, 0.5f));
    }
}

/// Activation `A` on a raw vector: sanitize, then the function.
template <neat::Activation A, class D, class V = hn::Vec<D>>
HWY_INLINE V ActivateT(D d, V x) {
    if constexpr (A == neat::Activation::Tanh) {
        // TanhRational's own clamp (+-9.1) subsumes the +-64 one: same result, 2 ops fewer.
        return TanhRational(d, hn::IfThenElseZero(hn::Eq(x, x), x));
    } else {
        return ActivateSanitized<A>(d, SanitizeInput(d, x));
    }
}

/// Activation `A` on a vector known to hold no NaN and to lie within A's input clamp (+-kTanhClamp
/// for tanh, +-kInputLimit otherwise): ActivateT's result bit for bit, without the clamps, which
/// would change nothing (net/batched.h: BatchedNetwork's range analysis proves it per node).
template <neat::Activation A, class D, class V = hn::Vec<D>>
HWY_INLINE V ActivateInRange(D d, V x) {
    if constexpr (A == neat::Activation::Tanh) {
        return TanhRational<false>(d, x);
    } else {
        return ActivateSanitized<A>(d, x);
    }
}

/// Runtime-selected activation (a switch; hoist it out of hot loops where possible).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Activate(D d, neat::Activation a, V x) {
    using neat::Activation;
    switch (a) {
        case Activation::BipolarSigmoid: return ActivateT<Activation::BipolarSigmoid>(d, x);
        case Activation::Tanh: return ActivateT<Activation::Tanh>(d, x);
        case Activation::Sine: return ActivateT<Activation::Sine>(d, x);
        case Activation::Cosine: return ActivateT<Activation::Cosine>(d, x);
        case Activation::Tangent: return ActivateT<Activation::Tangent>(d, x);
        case Activation::Ramp: return ActivateT<Activation::Ramp>(d, x);
        case Activation::Step: return ActivateT<Activation::Step>(d, x);
        case Activation::Gaussian: return ActivateT<Activation::Gaussian>(d, x);
        case Activation::Abs: return ActivateT<Activation::Abs>(d, x);
        case Activation::Identity: return ActivateT<Activation::Identity>(d, x);
        case Activation::Sigmoid: return ActivateT<Activation::Sigmoid>(d, x);
    }
    return hn::Zero(d);
}

}  // namespace neatfx::net::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
