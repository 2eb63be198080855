// Activation functions: bounded and finite on hostile inputs, scalar == vector (bit for bit, on
// every Highway target this CPU supports), and close to the <cmath> definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hwy/targets.h"
#include "neat/activation.h"
#include "net/activation.h"

namespace neatfx::net {
namespace {

using neat::Activation;

/// Every activation function.
std::vector<Activation> all_activations() {
    std::vector<Activation> v;
    for (int i = 0; i < neat::kActivationCount; ++i) v.push_back(static_cast<Activation>(i));
    return v;
}

/// The closed range each function's output must lie in.
std::pair<float, float> output_range(Activation a) {
    switch (a) {
        case Activation::Tangent: return {-kTangentLimit, kTangentLimit};
        case Activation::Abs: return {0.0f, kInputLimit};
        case Activation::Identity: return {-kInputLimit, kInputLimit};
        case Activation::Sigmoid: return {0.0f, 1.0f};
        default: return {-1.0f, 1.0f};
    }
}

std::vector<float> hostile_inputs() {
    const float inf = std::numeric_limits<float>::infinity();
    return {std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
            inf, -inf, 1e30f, -1e30f, std::numeric_limits<float>::max(),
            -std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min(), 0.0f,
            -0.0f, 64.0f, -64.0f, 63.999f, 88.8f, -104.5f, 1.5707964f, -1.5707964f};
}

/// Runs `body` once per Highway target this CPU supports (the dispatch picks each in turn).
template <class F>
void for_each_target(F&& body) {
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        SCOPED_TRACE(hwy::TargetName(target));
        body();
    }
    hwy::SetSupportedTargetsForTest(0);
}

TEST(Activation, HostileInputsGiveFiniteBoundedOutputsScalarAndVector) {
    for_each_target([] {
        for (Activation a : all_activations()) {
            SCOPED_TRACE(std::string(neat::activation_name(a)));
            const auto [lo, hi] = output_range(a);
            std::vector<float> in;
            for (int rep = 0; rep < 8; ++rep)  // long enough for full vectors and a tail
                for (float x : hostile_inputs()) in.push_back(x);
            std::vector<float> vec(in.size());
            activate_span(a, in, vec);
            for (size_t i = 0; i < in.size(); ++i) {
                const float s = activate(a, in[i]);
                const float l = activate_libm(a, in[i]);
                for (float y : {s, vec[i], l}) {
                    EXPECT_TRUE(std::isfinite(y)) << "x=" << in[i];
                    EXPECT_GE(y, lo) << "x=" << in[i];
                    EXPECT_LE(y, hi) << "x=" << in[i];
                }
            }
        }
    });
}

TEST(Activation, NaNMapsToActivationOfZero) {
    for (Activation a : all_activations())
        EXPECT_EQ(activate(a, std::numeric_limits<float>::quiet_NaN()), activate(a, 0.0f))
            << neat::activation_name(a);
}

TEST(Activation, VectorFormEqualsScalarFormOverASweep) {
    std::vector<float> in;
    for (float x = -70.0f; x <= 70.0f; x += 0.00731f) in.push_back(x);
    for_each_target([&] {
        for (Activation a : all_activations()) {
            std::vector<float> vec(in.size());
            activate_span(a, in, vec);
            size_t mismatches = 0;
            for (size_t i = 0; i < in.size(); ++i)
                if (!(vec[i] == activate(a, in[i]))) ++mismatches;
            EXPECT_EQ(mismatches, 0u) << neat::activation_name(a);
        }
    });
}

TEST(Activation, CloseToTheCmathDefinitions) {
    for (Activation a : all_activations()) {
        SCOPED_TRACE(std::string(neat::activation_name(a)));
        double worst = 0.0;
        for (float x = -70.0f; x <= 70.0f; x += 0.00317f) {
            const float s = activate(a, x), l = activate_libm(a, x);
            double tol = 4e-6;
            if (a == Activation::Tangent) {
                // tan is ill-conditioned: allow its slope times the argument's rounding.
                const double t = std::tan(static_cast<double>(sanitize_input(x)));
                if (std::fabs(t) > 1e3) continue;  // at a pole the clamp's sign is arbitrary
                tol = 4e-6 + 1e-6 * (1.0 + t * t) * std::max(1.0f, std::fabs(x));
            }
            EXPECT_NEAR(s, l, tol) << "x=" << x;
            worst = std::max(worst, std::fabs(static_cast<double>(s) - l));
        }
        RecordProperty(std::string(neat::activation_name(a)) + "_max_abs_error",
                       std::to_string(worst));
    }
}

TEST(Activation, TanhSaturatesExactlyAndNeverLeavesPlusMinusOne) {
    std::vector<float> in;
    for (float x = 6.5f; x <= 9.5f; x = std::nextafter(x, 10.0f)) in.push_back(x);
    for_each_target([&] {
        std::vector<float> out(in.size());
        activate_span(Activation::Tanh, in, out);
        float worst = 0.0f;
        for (float y : out) worst = std::max(worst, y);
        EXPECT_LE(worst, 1.0f);
        EXPECT_EQ(activate(Activation::Tanh, 9.1f), 1.0f);
        EXPECT_EQ(activate(Activation::Tanh, 1e30f), 1.0f);
        EXPECT_EQ(activate(Activation::Tanh, -100.0f), -1.0f);
        for (size_t i = 0; i < in.size(); i += 997)
            EXPECT_NEAR(out[i], std::tanh(static_cast<double>(in[i])), 4e-7) << in[i];
    });
    for (float x = -8.0f; x <= 8.0f; x += 0.000731f)
        EXPECT_NEAR(activate(Activation::Tanh, x), std::tanh(static_cast<double>(x)), 4e-7) << x;
}

TEST(Activation, KnownValues) {
    EXPECT_FLOAT_EQ(activate(Activation::Tanh, 0.5f), std::tanh(0.5f));
    EXPECT_EQ(activate(Activation::Step, 0.0f), 1.0f);
    EXPECT_EQ(activate(Activation::Step, -1e-30f), -1.0f);
    EXPECT_EQ(activate(Activation::Ramp, 3.0f), 1.0f);
    EXPECT_EQ(activate(Activation::Identity, 1e9f), kInputLimit);
    EXPECT_EQ(activate(Activation::Abs, -2.5f), 2.5f);
    EXPECT_NEAR(activate(Activation::Sigmoid, 0.0f), 0.5f, 1e-7);
    EXPECT_NEAR(activate(Activation::BipolarSigmoid, 0.0f), 0.0f, 1e-7);
    EXPECT_NEAR(activate(Activation::Gaussian, 0.0f), 1.0f, 1e-7);
    EXPECT_NEAR(activate(Activation::Cosine, 0.0f), 1.0f, 1e-7);
    EXPECT_EQ(activate(Activation::Tangent, 1.5f), kTangentLimit);
    EXPECT_EQ(activate(Activation::Tangent, -1.5f), -kTangentLimit);
}

}  // namespace
}  // namespace neatfx::net
