// Generation shapes (paper III-A: the volume within which particles spawn), centred on the
// system position (the origin of system space). `size` is EffectSettings::shape_size, in units:
//
//   point           the origin
//   sphere          uniform in the ball of radius size.x
//   sphere_surface  uniform on the sphere of radius size.x
//   box             uniform in the box [-size, +size] (size = half extents)
//   disk            uniform in the disk of radius size.x in the xz plane (y = 0)
//   ring            uniform on the circle of radius size.x in the xz plane
//   line            uniform on the segment from -size to +size
//   cone            uniform in the cone with its apex at the origin, axis +y, height size.y and
//                   radius size.x at the top (y = size.y)
//
// Each sample draws a fixed number of values from the generator (no rejection), so a seed always
// gives the same points.
#pragma once

#include "fx/settings.h"
#include "fx/vec3.h"
#include "neat/random.h"

namespace neatfx::fx {

/// One point of `shape` (size in units, see above), drawn from `rng`; ~20-60 ns.
Vec3 sample_shape(Shape shape, Vec3 size, Rng& rng);

/// True for the shapes whose points lie on a surface or curve, not in a volume (sphere_surface,
/// ring, line, point).
bool shape_is_surface(Shape shape);

/// True if `p` belongs to the shape within `tolerance` units (for surface shapes: lies on it).
bool shape_contains(Shape shape, Vec3 size, Vec3 p, float tolerance = 1e-4f);

}  // namespace neatfx::fx
