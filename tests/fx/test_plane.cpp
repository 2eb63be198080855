// The plane class: each particle is a quad of four corners that start as a square of quad_size
// in the xz plane; per corner the network reads Px Pz and Dc (distance to the quad's centre) and
// gives Vx Vz R G B; every corner rises at the fixed y velocity, so the quad stays coplanar.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fx_test_util.h"

namespace neatfx::fx {
namespace {

using testing::wired_effect;

constexpr float kTol = 2e-5f;

EffectSettings plane_settings() {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.max_particles = 100;
    s.emission_rate = 0.0f;
    s.burst_count = 50;
    s.ttl_min = s.ttl_max = 1000.0f;
    s.shape = Shape::Box;
    s.shape_size = {1.0f, 0.5f, 1.0f};
    s.quad_size = 0.6f;
    s.rise_speed = 0.75f;
    s.max_speed = 2.0f;
    s.speed_scale = 1.25f;
    return s;
}

float colour(float o) { return (std::tanh(o) + 1.0f) * 0.5f; }

TEST(Plane, QuadsStartAsSquaresOfQuadSizeInTheXzPlane) {
    const EffectSettings s = plane_settings();
    System sys(wired_effect(EffectClass::Plane, s, {}), 1);  // zero outputs: V = 0
    sys.step_fixed();
    ASSERT_EQ(sys.count(), 50u);
    EXPECT_EQ(sys.elements_per_owner(), 4u);
    EXPECT_EQ(sys.element_count(), 200u);
    for (size_t q = 0; q < sys.count(); ++q) {
        for (size_t c = 0; c < 4; ++c) {
            const Vec3 a = sys.corner(q, c), b = sys.corner(q, (c + 1) % 4);
            EXPECT_NEAR(length(b - a), s.quad_size, 1e-5f);
            EXPECT_EQ(a.y, b.y);
        }
        EXPECT_NEAR(length(sys.corner(q, 2) - sys.corner(q, 0)), s.quad_size * std::sqrt(2.0f), 1e-5f);
    }
}

TEST(Plane, NetworkReadsCornerXzAndDistanceToQuadCentre) {
    const EffectSettings s = plane_settings();
    const CheckedEffect e = wired_effect(EffectClass::Plane, s,
                                  {{"Px", "Vx", 1.0}, {"Pz", "Vz", -1.0}, {"Dc", "R", 1.0},
                                   {"Px", "G", 0.5}, {"Pz", "G", 0.5}, {"bias", "B", -1.0},
                                   {"Dc", "Vx", 2.0}});
    System sys(e, 2);
    EXPECT_EQ(sys.program().input_names, (std::vector<std::string>{"Px", "Pz", "Dc"}));
    EXPECT_EQ(sys.program().output_names, (std::vector<std::string>{"Vx", "Vz", "R", "G", "B"}));
    for (int i = 0; i < 5; ++i) sys.step_fixed();  // warp the quads first
    const ElementView b = sys.elements();
    const std::vector<float> x(b.px.begin(), b.px.end()), y(b.py.begin(), b.py.end()),
        z(b.pz.begin(), b.pz.end());
    sys.step_fixed();
    const ElementView v = sys.elements();
    const float st = static_cast<float>(1.25 * kFixedStep);
    for (size_t q = 0; q < sys.count(); ++q) {
        const float cx = (x[4 * q] + x[4 * q + 1] + x[4 * q + 2] + x[4 * q + 3]) / 4;
        const float cz = (z[4 * q] + z[4 * q + 1] + z[4 * q + 2] + z[4 * q + 3]) / 4;
        for (size_t i = 4 * q; i < 4 * q + 4; ++i) {
            const float dc = std::hypot(x[i] - cx, z[i] - cz);
            const float vx = 2.0f * std::tanh(x[i] + 2.0f * dc), vz = 2.0f * std::tanh(-z[i]);
            EXPECT_NEAR(v.vx[i], vx, kTol);
            EXPECT_NEAR(v.vz[i], vz, kTol);
            EXPECT_EQ(v.vy[i], s.rise_speed);  // fixed, not from the network
            EXPECT_NEAR(v.px[i], x[i] + st * vx, kTol);
            EXPECT_NEAR(v.pz[i], z[i] + st * vz, kTol);
            EXPECT_NEAR(v.py[i], y[i] + st * s.rise_speed, kTol);
            EXPECT_NEAR(v.r[i], colour(dc), kTol);
            EXPECT_NEAR(v.g[i], colour(0.5f * x[i] + 0.5f * z[i]), kTol);
            EXPECT_NEAR(v.b[i], colour(-1.0f), kTol);
        }
    }
}

TEST(Plane, CornersStayCoplanarFor10000Steps) {
    EffectSettings s = plane_settings();
    s.emission_rate = 40.0f;
    s.ttl_min = 0.5f;
    s.ttl_max = 3.0f;
    for (neat::Activation act : {neat::Activation::Sine, neat::Activation::Tangent}) {
        CheckedEffect e = testing::evolved_effect(EffectClass::Plane, act, 7);
        e = testing::with_settings(e, s);
        System sys(e, 7);
        for (int step = 0; step < 10000; ++step) {
            sys.step_fixed();
            const ElementView v = sys.elements();
            for (size_t q = 0; q < sys.count(); ++q) {
                const float y = v.py[4 * q];
                ASSERT_EQ(v.py[4 * q + 1], y) << "step " << step << " quad " << q;
                ASSERT_EQ(v.py[4 * q + 2], y);
                ASSERT_EQ(v.py[4 * q + 3], y);
            }
        }
        EXPECT_GT(sys.count(), 10u);
        EXPECT_TRUE(testing::all_finite(sys));
    }
}

}  // namespace
}  // namespace neatfx::fx
