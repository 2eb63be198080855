// Generation shapes: samples lie inside their volume (surface shapes: on their surface), fill it
// (not all at the centre), and are deterministic from the generator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fx/shapes.h"

namespace neatfx::fx {
namespace {

const Vec3 kSize = {0.7f, 1.3f, 0.4f};

TEST(Shapes, SamplesLieInsideTheirShape) {
    for (int i = 0; i < kShapeCount; ++i) {
        const auto shape = static_cast<Shape>(i);
        Rng rng(100 + i);
        for (int k = 0; k < 20000; ++k) {
            const Vec3 p = sample_shape(shape, kSize, rng);
            ASSERT_TRUE(shape_contains(shape, kSize, p)) << shape_name(shape) << " sample " << k
                                                         << ": " << p.x << " " << p.y << " " << p.z;
        }
    }
}

TEST(Shapes, SurfaceShapesSampleOnTheSurface) {
    Rng rng(5);
    for (int k = 0; k < 10000; ++k) {
        EXPECT_NEAR(length(sample_shape(Shape::SphereSurface, kSize, rng)), kSize.x, 1e-5f);
        const Vec3 r = sample_shape(Shape::Ring, kSize, rng);
        EXPECT_EQ(r.y, 0.0f);
        EXPECT_NEAR(std::hypot(r.x, r.z), kSize.x, 1e-5f);
        EXPECT_EQ(sample_shape(Shape::Point, kSize, rng), Vec3{});
        EXPECT_EQ(sample_shape(Shape::Disk, kSize, rng).y, 0.0f);
    }
}

TEST(Shapes, VolumeShapesFillTheirVolume) {
    // The outer shell of a uniform ball of radius r (radius > 0.9 r) holds 1 - 0.9^3 = 27%.
    Rng rng(9);
    int shell = 0, inner = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const float d = length(sample_shape(Shape::Sphere, kSize, rng));
        shell += d > 0.9f * kSize.x;
        inner += d < 0.5f * kSize.x;
    }
    EXPECT_NEAR(shell / double(n), 0.271, 0.02);
    EXPECT_NEAR(inner / double(n), 0.125, 0.02);
    // Box: each coordinate uniform in [-s, s]: mean 0, reaches near both faces.
    float lo = 0, hi = 0;
    double mean = 0;
    for (int k = 0; k < n; ++k) {
        const Vec3 p = sample_shape(Shape::Box, kSize, rng);
        lo = std::min(lo, p.y);
        hi = std::max(hi, p.y);
        mean += p.y;
    }
    EXPECT_LT(lo, -0.99f * kSize.y);
    EXPECT_GT(hi, 0.99f * kSize.y);
    EXPECT_NEAR(mean / n, 0.0, 0.03);
    // Cone: 1 - 0.5^3 = 87.5% of the volume lies above half height.
    int upper = 0;
    for (int k = 0; k < n; ++k) upper += sample_shape(Shape::Cone, kSize, rng).y > 0.5f * kSize.y;
    EXPECT_NEAR(upper / double(n), 0.875, 0.015);
    // Disk: 25% within half the radius.
    int centre = 0;
    for (int k = 0; k < n; ++k) {
        const Vec3 p = sample_shape(Shape::Disk, kSize, rng);
        centre += std::hypot(p.x, p.z) < 0.5f * kSize.x;
    }
    EXPECT_NEAR(centre / double(n), 0.25, 0.015);
}

TEST(Shapes, SameSeedSamePoints) {
    for (int i = 0; i < kShapeCount; ++i) {
        Rng a(42), b(42);
        for (int k = 0; k < 100; ++k)
            EXPECT_EQ(sample_shape(static_cast<Shape>(i), kSize, a),
                      sample_shape(static_cast<Shape>(i), kSize, b));
    }
}

TEST(Shapes, ContainsRejectsPointsOutside) {
    EXPECT_FALSE(shape_contains(Shape::Sphere, kSize, {0.8f, 0, 0}));
    EXPECT_FALSE(shape_contains(Shape::SphereSurface, kSize, {0.3f, 0, 0}));
    EXPECT_FALSE(shape_contains(Shape::Box, kSize, {0, 1.4f, 0}));
    EXPECT_FALSE(shape_contains(Shape::Disk, kSize, {0.1f, 0.1f, 0}));
    EXPECT_FALSE(shape_contains(Shape::Ring, kSize, {0.1f, 0, 0}));
    EXPECT_FALSE(shape_contains(Shape::Line, kSize, {0.7f, 0, 0}));
    EXPECT_TRUE(shape_contains(Shape::Line, kSize, {0.35f, 0.65f, 0.2f}));
    EXPECT_FALSE(shape_contains(Shape::Cone, kSize, {0.5f, 0.1f, 0}));
    EXPECT_TRUE(shape_contains(Shape::Cone, kSize, {0.5f, 1.2f, 0}));
    EXPECT_TRUE(shape_is_surface(Shape::Ring));
    EXPECT_FALSE(shape_is_surface(Shape::Cone));
}

}  // namespace
}  // namespace neatfx::fx
