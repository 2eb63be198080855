// The SIMD passes of the chunk step (fx/system_update.cpp), over one chunk's columns, Highway
// dispatched at run time. f bounds an output: net/'s tanh when `squash` (outputs that can leave
// [-1, 1]), else a clamp to [-1, 1]; NaN -> 0 either way. Every lane is computed alike, so
// results do not depend on where a chunk starts; each pass does the scalar formulas' operations
// in their order (no fused multiply-adds), so fusing passes changes no result.
#pragma once

#include <cstddef>
#include <cstdint>

namespace neatfx::fx::kernels {

/// dist[i] = |(x[i], y[i], z[i]) - (tx, ty, tz)|, units.
void distance3(const float* x, const float* y, const float* z, float tx, float ty, float tz,
               float* dist, size_t n);

/// life[i] = age[i] / ttl[i] (the Age input and the life curves' fraction, before the clamp).
void life_fraction(const float* age, const float* ttl, float* life, size_t n);

/// One axis of the physics: v[i] = max_speed * f(v[i]) (units/s), then p[i] += st * v[i]
/// with st = S * T (paper eq. 1).
void velocity(float* v, float* p, float max_speed, float st, bool squash, size_t n);

/// The cartesian step of all three axes in one pass: velocity() on x, y and z, then gravity()
/// on y (a gravity of 0 skips it: it would change nothing).
void motion(float* vx, float* vy, float* vz, float* px, float* py, float* pz, const float* age,
            float max_speed, float st, float gravity, bool squash, size_t n);

/// Gravity: fall = g * age[i]; vy[i] -= fall; py[i] -= st * fall.
void gravity(float* vy, float* py, const float* age, float g, float st, size_t n);

/// A velocity frame (the frame's velocities in vx, vy, vz, already bounded) turned into x, y, z
/// and moved by st: out from `axis` (cylinder) or from the centre (sphere), along it, around
/// it; `fallback` is the outward direction on the axis. plane: no y motion and no along.
struct Frame {
    float axis[3];
    float fallback[3];
    bool sphere = false;
    bool plane = false;
};
void frame(float* vx, float* vy, float* vz, float* px, float* py, float* pz, const Frame& f,
           float st, size_t n);

/// How an element looks: colour c = (f(c) + 1) / 2; the Size output s = base * (1 + f(s)) and
/// the A output a = (f(a) + 1) / 2 when the network has them; then, with `curves`, the life
/// curves on life = clamp(life_raw, 0, 1): alpha = (A or 1) * smooth(min(1, life * in_scale +
/// in_bias)) * smooth(min(1, (1 - life) * out_scale + out_bias)), smooth(x) = x x (3 - 2 x), and
/// size = (Size or base) * (grow0 + grow1 * life).
struct Look {
    bool squash = true;
    bool net_size = false, net_alpha = false;
    bool curves = false;
    float base_size = 1.0f;
    float in_scale = 0.0f, in_bias = 1.0f, out_scale = 0.0f, out_bias = 1.0f;
    float grow0 = 1.0f, grow1 = 0.0f;
};
void look(float* r, float* g, float* b, float* size, float* alpha, const float* life_raw,
          const Look& look, size_t n);

/// age[i] += dt (seconds); lists first + i for each i that now has age[i] >= ttl[i] in `dead`,
/// in increasing order (writing nothing past them), and returns how many.
size_t age(float* age, const float* ttl, float dt, uint32_t first, uint32_t* dead, size_t n);

}  // namespace neatfx::fx::kernels
