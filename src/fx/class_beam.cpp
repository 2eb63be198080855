// The beam class: curves through control points from the system to its target, a fixed number
// born at once and reborn in place. Its description, its birth (points along the line), its
// distance input (to the target), its move (the frame's axis along the beam, the pinned ends) and
// its read-back: the control points and the curve through them (Bezier, spline or polyline).
#include <algorithm>
#include <array>

#include "fx/class_step.h"
#include "fx/shapes.h"
#include "fx/system.h"

namespace neatfx::fx {

const ClassInfo& beam_info() {
    static const ClassInfo info{
        .cls = EffectClass::Beam,
        .name = "beam",
        .help = "Beam: a line of particles between two points, like lightning or a laser",
        .noun = "beam",
        .geometry = Geometry::Curves,
        .emits = false,
        .trails = false,
        .planar = false,
        .distance = Input::Dt,
        .engine_refusal = "the beam class (curves through moving control points)",
        .engine_heads = false,
    };
    return info;
}

void beam_place(const EffectSettings& s, Rng& rng, const OwnerColumns& c) {
    // Control points evenly along system -> target, each jittered by the shape.
    const size_t E = c.elements;
    for (size_t k = 0; k < E; ++k) {
        const float t = static_cast<float>(k) / static_cast<float>(E - 1);
        const Vec3 on_line = s.beam_target * t;
        const bool pinned = s.beam_pin_ends && (k == 0 || k == E - 1);
        const Vec3 jitter = sample_shape(s.shape, s.shape_size, rng);
        const Vec3 p = pinned ? on_line : on_line + jitter;
        c.px[k] = p.x;
        c.py[k] = p.y;
        c.pz[k] = p.z;
    }
}

void beam_distance(const EffectSettings& s, const ChunkColumns& c, float* dist) {
    const Vec3 t = s.beam_target;
    kernels::distance3(c.px, c.py, c.pz, t.x, t.y, t.z, dist, c.n);
}

void beam_move(const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m) {
    // The frame's axis runs to the target, read every step: a game may move it.
    Vec3 axis{0.0f, 1.0f, 0.0f};
    const float len = length(s.beam_target);
    if (len > 1e-6f) axis = s.beam_target * (1.0f / len);
    generic_move(s, c, m, axis);
    if (!s.beam_pin_ends) return;
    const size_t E = c.per_owner;
    for (size_t b = 0; b < c.n; b += E) {
        const size_t last = b + E - 1;
        c.px[b] = c.py[b] = c.pz[b] = c.vx[b] = c.vy[b] = c.vz[b] = 0.0f;
        c.px[last] = s.beam_target.x;
        c.py[last] = s.beam_target.y;
        c.pz[last] = s.beam_target.z;
        c.vx[last] = c.vy[last] = c.vz[last] = 0.0f;
    }
}

Vec3 System::control_point(size_t beam, size_t k) const {
    const size_t e = beam * per_owner_ + k;
    return {cols_[Px][e], cols_[Py][e], cols_[Pz][e]};
}

BeamSample System::beam_sample(size_t beam, float t) const {
    std::array<Vec3, 64> pos, rgb, size_alpha;  // the curve's control values, per quantity
    const size_t K = std::min<size_t>(per_owner_, pos.size());
    for (size_t k = 0; k < K; ++k) {
        const size_t e = beam * per_owner_ + k;
        pos[k] = {cols_[Px][e], cols_[Py][e], cols_[Pz][e]};
        rgb[k] = {cols_[R][e], cols_[G][e], cols_[B][e]};
        size_alpha[k] = {cols_[Size][e], cols_[Alpha][e], 0.0f};
    }
    const BeamCurve curve = effect_.settings.beam_curve;
    const Vec3 p = curve_point(curve, {pos.data(), K}, t);
    const Vec3 c = curve_point(curve, {rgb.data(), K}, t);
    const Vec3 sa = curve_point(curve, {size_alpha.data(), K}, t);
    // A spline can overshoot its points: colours and alpha stay in 0..1, sizes non-negative.
    return {p, std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f), std::clamp(c.z, 0.0f, 1.0f),
            std::max(sa.x, 0.0f), std::clamp(sa.y, 0.0f, 1.0f)};
}

Vec3 System::beam_point(size_t beam, float t) const { return beam_sample(beam, t).position; }

Vec3 curve_point(BeamCurve curve, std::span<const Vec3> points, float t) {
    const size_t n = std::min<size_t>(points.size(), 64);
    if (curve == BeamCurve::Bezier || n < 2) return bezier_point(points.first(n), t);
    const float x = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(n - 1);
    const size_t i = std::min<size_t>(static_cast<size_t>(x), n - 2);
    const float u = x - static_cast<float>(i);
    const Vec3 p1 = points[i], p2 = points[i + 1];
    if (curve == BeamCurve::Polyline) return lerp(p1, p2, u);
    // Catmull-Rom (uniform), the ends repeated.
    const Vec3 p0 = i > 0 ? points[i - 1] : p1;
    const Vec3 p3 = i + 2 < n ? points[i + 2] : p2;
    const float u2 = u * u, u3 = u2 * u;
    const float w0 = -0.5f * u3 + u2 - 0.5f * u, w1 = 1.5f * u3 - 2.5f * u2 + 1.0f;
    const float w2 = -1.5f * u3 + 2.0f * u2 + 0.5f * u, w3 = 0.5f * u3 - 0.5f * u2;
    return p0 * w0 + p1 * w1 + p2 * w2 + p3 * w3;
}

Vec3 bezier_point(std::span<const Vec3> control, float t) {
    std::array<Vec3, 64> p;
    const size_t n = std::min<size_t>(control.size(), p.size());
    if (n == 0) return {};
    std::copy_n(control.begin(), n, p.begin());
    for (size_t level = n - 1; level > 0; --level)
        for (size_t i = 0; i < level; ++i) p[i] = lerp(p[i], p[i + 1], t);
    return p[0];
}

}  // namespace neatfx::fx
