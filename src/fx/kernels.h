// The SIMD loops of the chunk pass (fx/system_update.cpp), over one chunk's columns, Highway
// dispatched at run time. f bounds an output: net/'s tanh when `squash` (outputs that can leave
// [-1, 1]), else a clamp to [-1, 1]; NaN -> 0 either way. Every lane is computed alike, so
// results do not depend on where a chunk starts.
#pragma once

#include <cstddef>

namespace neatfx::fx::kernels {

/// dist[i] = |(x[i], y[i], z[i]) - (tx, ty, tz)|, units.
void distance3(const float* x, const float* y, const float* z, float tx, float ty, float tz,
               float* dist, size_t n);

/// One axis of the physics: v[i] = max_speed * f(v[i]) (units/s), then p[i] += st * v[i]
/// with st = S * T (paper eq. 1).
void velocity(float* v, float* p, float max_speed, float st, bool squash, size_t n);

/// Colour and alpha: c[i] = (f(c[i]) + 1) / 2, in [0, 1].
void unit(float* c, bool squash, size_t n);

/// The Size output: s[i] = base * (1 + f(s[i])), in [0, 2 base].
void size(float* s, float base, bool squash, size_t n);

/// age[i] += dt (seconds); returns how many now have age[i] >= ttl[i].
size_t age(float* age, const float* ttl, float dt, size_t n);

}  // namespace neatfx::fx::kernels
