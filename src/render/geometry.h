// CPU-side geometry for the renderer (no GL here): billboard instances and the world-space
// triangles of beam ribbons, plane quads, trail ribbons and the ground grid, built from a
// fx::System's read-only views each frame.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "fx/system.h"

namespace neatfx::render {

/// One billboard: position in system space (units), straight colour 0..1, alpha 0..1, width.
struct BillboardInstance {
    float x, y, z;
    float r, g, b, a;
    float size;  ///< units
};

/// One mesh vertex: world position (units), straight colour and alpha, texture coordinate, and
/// the projective weight q the shaders interpolate uv and colour with (1 but on plane quads).
struct MeshVertex {
    float x, y, z;
    float r, g, b, a;
    float u, v;
    float q = 1.0f;
};

/// A point on a ribbon's centre line.
struct RibbonPoint {
    glm::vec3 position;  ///< world units
    glm::vec4 colour;    ///< rgb 0..1, alpha 0..1
    float width;         ///< units
};

/// Appends a ribbon through `points` (>= 2) as triangles facing the eye around the tangent:
/// at each point the edge offset is +-width/2 along normalize(cross(tangent, eye - point)).
/// u runs 0..1 along the ribbon, or stays 0.5 when `cross_section` (a radial texture then
/// gives a soft line); v is 0..1 across.
void append_ribbon(std::vector<MeshVertex>& out, std::span<const RibbonPoint> points,
                   const glm::vec3& eye, bool cross_section);

/// Generic and trail particles (and, when `with_trail_points`, a trail system's trail points
/// first, oldest first per particle, sized trail_size * particle_size by fx) as billboards.
void build_billboards(const fx::System& system, bool with_trail_points,
                      std::vector<BillboardInstance>& out);

/// Stable back-to-front sort of billboards by their view depth (for alpha blending).
void sort_back_to_front(std::vector<BillboardInstance>& billboards, const glm::vec3& origin,
                        const glm::vec3& eye);

/// The fraction of a beam's curve at each end over which its alpha eases to 0 (soft tips).
inline constexpr float kBeamTip = 0.06f;

/// Each beam as a ribbon of `segments` pieces, width `width` (units), colour Bernstein-blended
/// from the control points, alpha eased to 0 over the last kBeamTip at each end (soft tips).
void build_beams(const fx::System& system, const glm::vec3& eye, int segments, float width,
                 bool cross_section, std::vector<MeshVertex>& out);

/// The four vertices of one plane quad (corners in order around it, coplanar), uv (0,0) (1,0)
/// (1,1) (0,1). A convex quad gets projective weights (Heckbert's quad mapping): q = 1/(1-s) at
/// a corner whose diagonal meets the other at fraction s from it, so texture and colour map
/// smoothly across both triangles instead of creasing along the diagonal (uv (0.5, 0.5) lies
/// where the diagonals cross). A concave, crossed or degenerate quad keeps q = 1.
std::array<MeshVertex, 4> plane_quad(const std::array<glm::vec3, 4>& corners,
                                     const std::array<glm::vec4, 4>& colours);

/// Each plane quad (plane_quad) as two triangles, corners 0 1 2 and 0 2 3; back to front by
/// centre depth when `sort`.
void build_planes(const fx::System& system, const glm::vec3& eye, bool sort,
                  std::vector<MeshVertex>& out);

/// Each trail particle's head and trail points as one ribbon (width = point size).
void build_trail_ribbons(const fx::System& system, const glm::vec3& eye,
                         std::vector<MeshVertex>& out);

/// Ground grid lines (pairs of vertices for GL_LINES) on the plane y = centre.y, centred on
/// `centre`, 2*half_lines+1 lines each way `spacing` units apart, fading towards the border.
void build_grid(const glm::vec3& centre, float spacing, int half_lines, const glm::vec4& colour,
                std::vector<MeshVertex>& out);

}  // namespace neatfx::render
