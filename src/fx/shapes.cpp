// Generation shapes: sampling and membership.
#include "fx/shapes.h"

#include <algorithm>
#include <cmath>

namespace neatfx::fx {

namespace {

constexpr double kTwoPi = 6.283185307179586;

float f(double x) { return static_cast<float>(x); }

/// Uniform on the unit sphere: z uniform in [-1, 1], azimuth uniform (Archimedes).
Vec3 unit_direction(Rng& rng) {
    const double z = rng.uniform(-1.0, 1.0);
    const double phi = kTwoPi * rng.uniform();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {f(r * std::cos(phi)), f(r * std::sin(phi)), f(z)};
}

}  // namespace

Vec3 sample_shape(Shape shape, Vec3 size, Rng& rng) {
    switch (shape) {
        case Shape::Point: return {};
        case Shape::Sphere: {
            const Vec3 d = unit_direction(rng);
            return d * f(size.x * std::cbrt(rng.uniform()));
        }
        case Shape::SphereSurface: return unit_direction(rng) * size.x;
        case Shape::Box:
            return {f(size.x * rng.uniform(-1.0, 1.0)), f(size.y * rng.uniform(-1.0, 1.0)),
                    f(size.z * rng.uniform(-1.0, 1.0))};
        case Shape::Disk: {
            const double r = size.x * std::sqrt(rng.uniform());
            const double phi = kTwoPi * rng.uniform();
            return {f(r * std::cos(phi)), 0.0f, f(r * std::sin(phi))};
        }
        case Shape::Ring: {
            const double phi = kTwoPi * rng.uniform();
            return {f(size.x * std::cos(phi)), 0.0f, f(size.x * std::sin(phi))};
        }
        case Shape::Line: return size * f(rng.uniform(-1.0, 1.0));
        case Shape::Cone: {
            // Height fraction h with density 3h^2 (cross-section grows as h^2): h = cbrt(u).
            const double h = std::cbrt(rng.uniform());
            const double r = size.x * h * std::sqrt(rng.uniform());
            const double phi = kTwoPi * rng.uniform();
            return {f(r * std::cos(phi)), f(size.y * h), f(r * std::sin(phi))};
        }
    }
    return {};
}

bool shape_is_surface(Shape shape) {
    return shape == Shape::Point || shape == Shape::SphereSurface || shape == Shape::Ring ||
           shape == Shape::Line;
}

bool shape_contains(Shape shape, Vec3 size, Vec3 p, float tolerance) {
    const float t = tolerance;
    const float rxz = std::sqrt(p.x * p.x + p.z * p.z);
    switch (shape) {
        case Shape::Point: return length(p) <= t;
        case Shape::Sphere: return length(p) <= size.x + t;
        case Shape::SphereSurface: return std::fabs(length(p) - size.x) <= t;
        case Shape::Box:
            return std::fabs(p.x) <= size.x + t && std::fabs(p.y) <= size.y + t &&
                   std::fabs(p.z) <= size.z + t;
        case Shape::Disk: return std::fabs(p.y) <= t && rxz <= size.x + t;
        case Shape::Ring: return std::fabs(p.y) <= t && std::fabs(rxz - size.x) <= t;
        case Shape::Line: {
            // p = size * s for some s in [-1, 1]: project and measure the distance.
            const float len2 = size.x * size.x + size.y * size.y + size.z * size.z;
            if (len2 <= 0.0f) return length(p) <= t;
            const float s =
                std::clamp((p.x * size.x + p.y * size.y + p.z * size.z) / len2, -1.0f, 1.0f);
            return length(p - size * s) <= t;
        }
        case Shape::Cone: {
            if (p.y < -t || p.y > size.y + t) return false;
            const float h = size.y > 0.0f ? std::clamp(p.y / size.y, 0.0f, 1.0f) : 1.0f;
            return rxz <= size.x * h + t;
        }
    }
    return false;
}

}  // namespace neatfx::fx
