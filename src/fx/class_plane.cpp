// The plane class: quads of four coupled corners in the xz plane that rise at a fixed speed. Its
// description, its birth (a square around a spawn point), its distance input (to the quad's
// centre; built with -fno-math-errno so the sqrt vectorises), its move and its corners' read-back.
#include <cmath>

#include "fx/class_step.h"
#include "fx/shapes.h"
#include "fx/system.h"

namespace neatfx::fx {

const ClassInfo& plane_info() {
    static const ClassInfo info{
        .cls = EffectClass::Plane,
        .name = "plane",
        .help = "Plane: a sheet of particles that ripples, like water or a flag",
        .noun = "sheet",
        .geometry = Geometry::Quads,
        .emits = true,
        .trails = false,
        .planar = true,
        .distance = Input::Dc,
        .engine_refusal = "the plane class (quads of four coupled corners)",
        .engine_heads = false,
    };
    return info;
}

void plane_place(const EffectSettings& s, Rng& rng, const OwnerColumns& c) {
    // A square of side quad_size in the xz plane around a spawn point; counter-clockwise seen
    // from +y. Every corner rises at the fixed y velocity.
    const Vec3 centre = sample_shape(s.shape, s.shape_size, rng);
    const float h = 0.5f * s.quad_size;
    const float dx[4] = {-h, -h, +h, +h}, dz[4] = {-h, +h, +h, -h};
    for (size_t k = 0; k < 4; ++k) {
        c.px[k] = centre.x + dx[k];
        c.py[k] = centre.y;
        c.pz[k] = centre.z + dz[k];
        c.vy[k] = s.rise_speed;
    }
}

void plane_distance(const ChunkColumns& c, float* dist) {
    const float* __restrict px = c.px;
    const float* __restrict pz = c.pz;
    for (size_t q = 0; q < c.n; q += 4) {  // distance to the quad's centre (same y)
        const float cx = ((px[q] + px[q + 1]) + (px[q + 2] + px[q + 3])) * 0.25f;
        const float cz = ((pz[q] + pz[q + 1]) + (pz[q + 2] + pz[q + 3])) * 0.25f;
        for (size_t k = q; k < q + 4; ++k) {
            const float dx = px[k] - cx, dz = pz[k] - cz;
            dist[k] = std::sqrt(dx * dx + dz * dz);
        }
    }
}

void plane_move(const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m) {
    // The fixed y velocity: every corner adds the same float to the same y, so the four corners
    // of a quad keep exactly equal y (coplanar) for ever, unless the network lifts each corner
    // itself (output_rise: warped quads). The frame is in the quads' plane.
    const size_t n = c.n;
    const float st = m.st;
    const bool cartesian = s.velocity_frame == VelocityFrame::Cartesian;
    const float move = cartesian ? st : 0.0f;
    kernels::velocity(c.vx, c.px, s.max_speed, move, m.squash, n);
    kernels::velocity(c.vz, c.pz, s.max_speed, move, m.squash, n);
    float* __restrict vy = c.vy;
    float* __restrict py = c.py;
    const float dy = st * s.rise_speed;
    if (s.output_rise) {  // the layout's Vy output (fx/layout.cpp)
        kernels::velocity(vy, py, s.max_speed, st, m.squash, n);
        for (size_t i = 0; i < n; ++i) vy[i] += s.rise_speed;
    }
    for (size_t i = 0; i < n; ++i) py[i] += dy;
    if (!cartesian) kernels::frame(c.vx, c.vy, c.vz, c.px, c.py, c.pz, frame_about(s, {0.0f, 1.0f, 0.0f}, true), st, n);
    if (m.age) kernels::gravity(c.vy, c.py, m.age, s.gravity, st, n);
}

Vec3 System::corner(size_t quad, size_t c) const {
    const size_t e = quad * 4 + c;
    return {cols_[Px][e], cols_[Py][e], cols_[Pz][e]};
}

}  // namespace neatfx::fx
