// Plane-quad geometry (render/geometry.h, plane_quad): the projective weights that keep a warped
// quad's texture and colour from creasing along the diagonal its two triangles share.
#include <gtest/gtest.h>

#include <array>

#include <glm/glm.hpp>

#include "render/geometry.h"

namespace neatfx::render {
namespace {

const std::array<glm::vec4, 4> kWhite = {glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f)};

/// (u, v) where the GPU would interpolate vertices a and b at fraction f of the edge between
/// them (in the quad's plane the interpolation is linear in (u q, v q, q)).
glm::vec2 uv_along(const MeshVertex& a, const MeshVertex& b, float f) {
    const float q = (1.0f - f) * a.q + f * b.q;
    return {((1.0f - f) * a.u * a.q + f * b.u * b.q) / q, ((1.0f - f) * a.v * a.q + f * b.v * b.q) / q};
}

TEST(PlaneQuad, ATrapezoidsTextureCentreSitsWhereItsDiagonalsCross) {
    // A trapezoid in the xz plane: the bottom edge twice as long as the top. Its diagonals cross
    // at 2/3 of the way from each bottom corner.
    const std::array<glm::vec3, 4> p = {glm::vec3(-1, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0.5f, 0, 1),
                                        glm::vec3(-0.5f, 0, 1)};
    const auto v = plane_quad(p, kWhite);
    EXPECT_FLOAT_EQ(v[0].q, 3.0f);  // 1 / (1 - 2/3)
    EXPECT_FLOAT_EQ(v[2].q, 1.5f);  // 1 / (2/3)
    EXPECT_FLOAT_EQ(v[1].q, 3.0f);
    EXPECT_FLOAT_EQ(v[3].q, 1.5f);
    // The crossing, reached along diagonal 0-2 (the edge both triangles share) and along
    // diagonal 1-3 (across the two triangles): the same uv, the quad's centre.
    for (const glm::vec2 uv : {uv_along(v[0], v[2], 2.0f / 3.0f), uv_along(v[1], v[3], 2.0f / 3.0f)}) {
        EXPECT_NEAR(uv.x, 0.5f, 1e-6f);
        EXPECT_NEAR(uv.y, 0.5f, 1e-6f);
    }
    // Corners keep their texture corners.
    EXPECT_EQ(v[0].u, 0.0f);
    EXPECT_EQ(v[2].u, 1.0f);
    EXPECT_EQ(v[2].v, 1.0f);
}

TEST(PlaneQuad, AParallelogramMapsAsTheAffineTrianglesDid) {
    const std::array<glm::vec3, 4> p = {glm::vec3(0, 2, 0), glm::vec3(2, 2, 0), glm::vec3(3, 2, 1),
                                        glm::vec3(1, 2, 1)};
    const auto v = plane_quad(p, kWhite);
    for (const auto& c : v) EXPECT_FLOAT_EQ(c.q, 2.0f);  // equal weights: no change after the divide
}

TEST(PlaneQuad, ConcaveCrossedAndDegenerateQuadsKeepWeightOne) {
    const std::array<std::array<glm::vec3, 4>, 3> quads = {{
        {glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(0.3f, 0, 0.3f), glm::vec3(0, 0, 2)},  // concave
        {glm::vec3(0, 0, 0), glm::vec3(1, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)},        // crossed
        {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(2, 0, 0), glm::vec3(3, 0, 0)},        // a line
    }};
    for (const auto& p : quads)
        for (const auto& c : plane_quad(p, kWhite)) EXPECT_EQ(c.q, 1.0f);
}

TEST(PlaneQuad, ColoursAndPositionsPassThrough) {
    const std::array<glm::vec3, 4> p = {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 0, 1), glm::vec3(0, 0, 1)};
    const std::array<glm::vec4, 4> c = {glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 0.5f), glm::vec4(0, 0, 1, 1),
                                        glm::vec4(1, 1, 0, 0.25f)};
    const auto v = plane_quad(p, c);
    for (size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(glm::vec3(v[k].x, v[k].y, v[k].z), p[k]);
        EXPECT_EQ(glm::vec4(v[k].r, v[k].g, v[k].b, v[k].a), c[k]);
    }
}

}  // namespace
}  // namespace neatfx::render
