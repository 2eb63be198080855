// The generic class: free particles born in the generation shape. Its description, its birth, its
// distance input (to the system centre) and its move, which trail particles and beam control
// points share; the velocity frames' axes (fx/kernels.h: frame).
#include <cmath>

#include "fx/class_step.h"
#include "fx/shapes.h"

namespace neatfx::fx {

const ClassInfo& generic_info() {
    static const ClassInfo info{
        .cls = EffectClass::Generic,
        .name = "generic",
        .help = "Generic: particles fly from a source, like fire, smoke or sparks",
        .noun = "",
        .geometry = Geometry::Particles,
        .emits = true,
        .trails = false,
        .planar = false,
        .distance = Input::Dc,
        .engine_refusal = "",
        .engine_heads = false,
    };
    return info;
}

void generic_place(const EffectSettings& s, Rng& rng, const OwnerColumns& c) {
    const Vec3 p = sample_shape(s.shape, s.shape_size, rng);
    c.px[0] = p.x;
    c.py[0] = p.y;
    c.pz[0] = p.z;
}

void generic_distance(const ChunkColumns& c, float* dist) {
    kernels::distance3(c.px, c.py, c.pz, 0.0f, 0.0f, 0.0f, dist, c.n);
}

kernels::Frame frame_about(const EffectSettings& s, Vec3 axis, bool plane) {
    // (first, along, around) -> x, y, z: first is out from the axis (cylinder) or the centre
    // (sphere); on the axis itself, out along the fallback.
    const Vec3 fallback = std::fabs(axis.y) < 0.9f ? cross(axis, Vec3{0, 1, 0}) : Vec3{1, 0, 0};
    kernels::Frame f{{axis.x, axis.y, axis.z}, {fallback.x, fallback.y, fallback.z}};
    f.plane = plane;
    f.sphere = s.velocity_frame == VelocityFrame::Sphere && !plane;
    return f;
}

void generic_move(const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m, Vec3 axis) {
    if (s.velocity_frame == VelocityFrame::Cartesian) {
        kernels::motion(c.vx, c.vy, c.vz, c.px, c.py, c.pz, m.age, s.max_speed, m.st,
                        m.age ? s.gravity : 0.0f, m.squash, c.n);
        return;
    }
    // Bounded first (a step of 0), then turned into x, y, z and moved.
    kernels::velocity(c.vx, c.px, s.max_speed, 0.0f, m.squash, c.n);
    kernels::velocity(c.vy, c.py, s.max_speed, 0.0f, m.squash, c.n);
    kernels::velocity(c.vz, c.pz, s.max_speed, 0.0f, m.squash, c.n);
    kernels::frame(c.vx, c.vy, c.vz, c.px, c.py, c.pz, frame_about(s, axis, false), m.st, c.n);
    if (m.age) kernels::gravity(c.vy, c.py, m.age, s.gravity, m.st, c.n);
}

}  // namespace neatfx::fx
