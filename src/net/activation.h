// The activation functions' maths, one definition for every evaluator: a scalar form that runs the
// vector code (net/activation-inl.h) on one lane, so both agree bit for bit; inputs clamped and NaN
// mapped to 0, so outputs are bounded. tanh is our own rational fit (docs/architecture.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "neat/activation.h"

namespace neatfx::net {

inline constexpr float kInputLimit = 64.0f;   ///< inputs are clamped to +-this before any function
inline constexpr float kTangentLimit = 4.0f;  ///< tangent output clamped to +-this
inline constexpr float kSigmoidSlope = 4.9f;  ///< NEAT's steepened sigmoid slope (2002 paper)

/// Our tanh: x P(x^2) / Q(x^2) on x clamped to +-kTanhClamp, the result clamped to [-1, 1]
/// (net/activation-inl.h, TanhRational; the shader generator writes the same function).
/// Coefficients highest power first: P has degree 5 in u = x^2, Q degree 3 (Q's constant is 1).
inline constexpr float kTanhClamp = 9.1f;
inline constexpr float kTanhP[6] = {1.7952518256378321647e-11f, -1.2672383141549607717e-8f,
                                    9.2353241880215458535e-6f,  0.0029176197470009914136f,
                                    0.12916472948685393444f,    0.99999997565918688041f};
inline constexpr float kTanhQ[4] = {0.00022764234672520107639f, 0.023750790844873225461f,
                                    0.46249767884388396828f, 1.0f};

/// NaN -> 0, then clamp to [-kInputLimit, kInputLimit] (+-Inf and +-1e30 become +-64).
inline float sanitize_input(float x) {
    if (!(x == x)) return 0.0f;
    return std::clamp(x, -kInputLimit, kInputLimit);
}

/// Applies `a` to one value: the scalar form, bit-identical to the vector form on this machine.
/// Costs one indirect call plus the one-lane maths (~5-20 ns). Always finite, |result| <= 64.
float activate(neat::Activation a, float x);

/// True if `a` never leaves [-1, 1] (identity, tangent and abs do).
constexpr bool within_unit(neat::Activation a) {
    return a != neat::Activation::Identity && a != neat::Activation::Tangent && a != neat::Activation::Abs;
}

/// Vector form over a span: out[i] = activate(a, in[i]); in and out may be the same span.
void activate_span(neat::Activation a, std::span<const float> in, std::span<float> out);

/// The same functions written with <cmath> (libm), in float; within a few ulp of `activate`
/// (absolute 1e-6 for outputs in [-1, 1]). The accuracy yardstick in tests, not used by evaluators.
inline float activate_libm(neat::Activation a, float x) {
    using neat::Activation;
    x = sanitize_input(x);
    switch (a) {
        case Activation::BipolarSigmoid: return 2.0f / (1.0f + std::exp(-kSigmoidSlope * x)) - 1.0f;
        case Activation::Tanh: return std::tanh(x);
        case Activation::Sine: return std::sin(x);
        case Activation::Cosine: return std::cos(x);
        case Activation::Tangent: return std::clamp(std::tan(x), -kTangentLimit, kTangentLimit);
        case Activation::Ramp: return std::clamp(x, -1.0f, 1.0f);
        case Activation::Step: return x < 0.0f ? -1.0f : 1.0f;
        case Activation::Gaussian: return 2.0f * std::exp(-x * x) - 1.0f;
        case Activation::Abs: return std::fabs(x);
        case Activation::Identity: return x;
        case Activation::Sigmoid: return 1.0f / (1.0f + std::exp(-kSigmoidSlope * x));
    }
    return 0.0f;
}

}  // namespace neatfx::net
