#include "render/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace neatfx::render {

namespace {

glm::vec3 to_glm(fx::Vec3 v) { return {v.x, v.y, v.z}; }

MeshVertex vertex(const glm::vec3& p, const glm::vec4& c, float u, float v) {
    return {p.x, p.y, p.z, c.r, c.g, c.b, c.a, u, v};
}

}  // namespace

void append_ribbon(std::vector<MeshVertex>& out, std::span<const RibbonPoint> points,
                   const glm::vec3& eye, bool cross_section) {
    const size_t n = points.size();
    if (n < 2) return;
    glm::vec3 last_side(0.0f);
    std::vector<std::array<MeshVertex, 2>> edges(n);
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3 a = points[i == 0 ? 0 : i - 1].position;
        const glm::vec3 b = points[i + 1 < n ? i + 1 : n - 1].position;
        const glm::vec3 tangent = b - a;
        glm::vec3 side = glm::cross(tangent, eye - points[i].position);
        const float len = glm::length(side);
        if (len > 1e-12f && std::isfinite(len)) {
            side /= len;
            if (glm::dot(side, last_side) < 0.0f) side = -side;  // no twists between points
            last_side = side;
        } else {
            side = last_side;  // tangent along the view ray (or a repeated point)
        }
        const glm::vec3 offset = side * (0.5f * points[i].width);
        const float u = cross_section ? 0.5f : float(i) / float(n - 1);
        edges[i][0] = vertex(points[i].position - offset, points[i].colour, u, 0.0f);
        edges[i][1] = vertex(points[i].position + offset, points[i].colour, u, 1.0f);
    }
    for (size_t i = 0; i + 1 < n; ++i) {
        out.insert(out.end(), {edges[i][0], edges[i][1], edges[i + 1][1], edges[i][0],
                               edges[i + 1][1], edges[i + 1][0]});
    }
}

void build_billboards(const fx::System& system, bool with_trail_points,
                      std::vector<BillboardInstance>& out) {
    out.clear();
    const fx::ElementView e = system.elements();
    const fx::ClassInfo& info = system.class_info();
    const size_t count = info.geometry == fx::Geometry::Particles ? e.px.size() : 0;
    if (with_trail_points && info.trails) {
        for (size_t p = 0; p < count; ++p) {
            const size_t n = system.trail_count(p);
            for (size_t k = n; k-- > 0;) {  // oldest first: newer points draw over older ones
                const fx::TrailPoint t = system.trail_point(p, k);
                if (t.alpha <= 0.0f || t.size <= 0.0f) continue;
                out.push_back({t.position.x, t.position.y, t.position.z, t.r, t.g, t.b, t.alpha,
                               t.size});
            }
        }
    }
    for (size_t i = 0; i < count; ++i) {
        out.push_back({e.px[i], e.py[i], e.pz[i], e.r[i], e.g[i], e.b[i], e.alpha[i], e.size[i]});
    }
}

void sort_back_to_front(std::vector<BillboardInstance>& billboards, const glm::vec3& origin,
                        const glm::vec3& eye) {
    std::stable_sort(billboards.begin(), billboards.end(),
                     [&](const BillboardInstance& a, const BillboardInstance& b) {
                         const glm::vec3 pa = origin + glm::vec3(a.x, a.y, a.z) - eye;
                         const glm::vec3 pb = origin + glm::vec3(b.x, b.y, b.z) - eye;
                         return glm::dot(pa, pa) > glm::dot(pb, pb);
                     });
}

void build_beams(const fx::System& system, const glm::vec3& eye, int segments, float width,
                 bool cross_section, std::vector<MeshVertex>& out) {
    if (system.class_info().geometry != fx::Geometry::Curves) return;
    const glm::vec3 origin = to_glm(system.position());
    segments = std::clamp(segments, 1, 4096);
    std::vector<RibbonPoint> points(size_t(segments) + 1);
    for (size_t beam = 0; beam < system.count(); ++beam) {
        for (int s = 0; s <= segments; ++s) {
            const float t = float(s) / float(segments);
            const fx::BeamSample b = system.beam_sample(beam, t);  // the curve and its blend
            // Soft ends: alpha eases in and out over the first and last kBeamTip of the curve.
            const float end = std::min(t, 1.0f - t) / kBeamTip;
            const float fade = end >= 1.0f ? 1.0f : end * end * (3.0f - 2.0f * end);
            points[size_t(s)] = {origin + to_glm(b.position), glm::vec4(b.r, b.g, b.b, b.alpha * fade), width};
        }
        append_ribbon(out, points, eye, cross_section);
    }
}

void build_planes(const fx::System& system, const glm::vec3& eye, bool sort,
                  std::vector<MeshVertex>& out) {
    if (system.class_info().geometry != fx::Geometry::Quads) return;
    const glm::vec3 origin = to_glm(system.position());
    const fx::ElementView e = system.elements();
    std::vector<size_t> order(system.count());
    std::iota(order.begin(), order.end(), size_t{0});
    if (sort) {
        std::vector<float> depth(order.size());
        for (size_t q = 0; q < order.size(); ++q) {
            glm::vec3 c(0.0f);
            for (size_t k = 0; k < 4; ++k) c += to_glm(system.corner(q, k));
            const glm::vec3 d = origin + c * 0.25f - eye;
            depth[q] = glm::dot(d, d);
        }
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t a, size_t b) { return depth[a] > depth[b]; });
    }
    for (size_t q : order) {
        std::array<glm::vec3, 4> corners;
        std::array<glm::vec4, 4> colours;
        for (size_t k = 0; k < 4; ++k) {
            const size_t i = q * 4 + k;
            corners[k] = origin + to_glm(system.corner(q, k));
            colours[k] = {e.r[i], e.g[i], e.b[i], e.alpha[i]};
        }
        const std::array<MeshVertex, 4> v = plane_quad(corners, colours);
        out.insert(out.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
    }
}

std::array<MeshVertex, 4> plane_quad(const std::array<glm::vec3, 4>& p,
                                     const std::array<glm::vec4, 4>& c) {
    static constexpr float kU[4] = {0, 1, 1, 0}, kV[4] = {0, 0, 1, 1};
    std::array<MeshVertex, 4> v;
    for (size_t k = 0; k < 4; ++k) v[k] = vertex(p[k], c[k], kU[k], kV[k]);
    // The diagonals p0 + s (p2 - p0) and p1 + t (p3 - p1) cross where both meet (coplanar).
    const glm::vec3 e = p[2] - p[0], f = p[3] - p[1], g = p[1] - p[0];
    const glm::vec3 n = glm::cross(e, f);
    const float nn = glm::dot(n, n);
    if (!(nn > 1e-12f * glm::dot(e, e) * glm::dot(f, f))) return v;  // parallel diagonals (or NaN)
    const float s = glm::dot(glm::cross(g, f), n) / nn;
    const float t = glm::dot(glm::cross(g, e), n) / nn;
    constexpr float kEdge = 1e-3f;  // the crossing must lie inside both diagonals
    if (!(s > kEdge && s < 1.0f - kEdge && t > kEdge && t < 1.0f - kEdge)) return v;
    v[0].q = 1.0f / (1.0f - s);
    v[2].q = 1.0f / s;
    v[1].q = 1.0f / (1.0f - t);
    v[3].q = 1.0f / t;
    return v;
}

void build_trail_ribbons(const fx::System& system, const glm::vec3& eye,
                         std::vector<MeshVertex>& out) {
    if (!system.class_info().trails) return;
    const glm::vec3 origin = to_glm(system.position());
    const fx::ElementView e = system.elements();
    const float trail_scale = system.settings().trail_size;
    std::vector<RibbonPoint> points;
    for (size_t p = 0; p < system.count(); ++p) {
        points.clear();
        points.push_back({origin + glm::vec3(e.px[p], e.py[p], e.pz[p]),
                          {e.r[p], e.g[p], e.b[p], e.alpha[p]}, e.size[p] * trail_scale});
        const size_t n = system.trail_count(p);
        for (size_t k = 0; k < n; ++k) {
            const fx::TrailPoint t = system.trail_point(p, k);
            points.push_back({origin + to_glm(t.position), {t.r, t.g, t.b, t.alpha}, t.size});
        }
        append_ribbon(out, points, eye, true);
    }
}

void build_grid(const glm::vec3& centre, float spacing, int half_lines, const glm::vec4& colour,
                std::vector<MeshVertex>& out) {
    half_lines = std::clamp(half_lines, 0, 1000);
    if (!(spacing > 0.0f) || !std::isfinite(spacing)) return;
    const float extent = spacing * float(half_lines);
    for (int i = -half_lines; i <= half_lines; ++i) {
        const float o = spacing * float(i);
        glm::vec4 c = colour;
        c.a *= half_lines > 0 ? 1.0f - 0.7f * std::abs(float(i)) / float(half_lines) : 1.0f;
        out.push_back(vertex(centre + glm::vec3(o, 0, -extent), c, 0, 0));
        out.push_back(vertex(centre + glm::vec3(o, 0, extent), c, 0, 0));
        out.push_back(vertex(centre + glm::vec3(-extent, 0, o), c, 0, 0));
        out.push_back(vertex(centre + glm::vec3(extent, 0, o), c, 0, 0));
    }
}

}  // namespace neatfx::render
