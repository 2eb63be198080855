// Private to fx/: the classes' parts of the System's step, as fx/effect_class.cpp dispatches them
// once per owner or per chunk (never per element) to the class files fx/class_<name>.cpp, and
// the declarations of those files' functions.
#pragma once

#include <cstddef>

#include "fx/effect_class.h"
#include "fx/kernels.h"
#include "neat/random.h"

namespace neatfx::fx {

/// One owner's position columns at its birth (its elements, from its first), and its y velocity.
struct OwnerColumns {
    float* px;
    float* py;
    float* pz;
    float* vy;
    size_t elements;
};

/// One chunk's element columns (whole owners), as the class's part of the step sees them.
struct ChunkColumns {
    float* px;
    float* py;
    float* pz;
    float* vx;
    float* vy;
    float* vz;
    size_t n;          ///< elements
    size_t per_owner;  ///< elements per owner
};

/// The motion pass's constants for one chunk: st = S * T, the owners' ages per element for
/// gravity (nullptr without gravity), and whether outputs are bounded by tanh.
struct ChunkMotion {
    float st;
    const float* age;
    bool squash;
};

// --- the dispatcher (fx/effect_class.cpp) ---

/// Places owner `o`'s elements at its birth (generation shape, the beam's line, the quad), with
/// the generator's draws in the class's order.
void place_owner(EffectClass cls, const EffectSettings& s, Rng& rng, const OwnerColumns& c);
/// The distance input of the chunk's elements into `dist`.
void chunk_distance(EffectClass cls, const EffectSettings& s, const ChunkColumns& c, float* dist);
/// The bounded velocities and P += S*V*T with gravity, in the effect's velocity frame, and
/// what the class holds fixed after the move (the beam's pinned ends).
void chunk_move(EffectClass cls, const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m);

// --- generic (fx/class_generic.cpp): particles; trail's particles move as these ---
const ClassInfo& generic_info();
void generic_place(const EffectSettings& s, Rng& rng, const OwnerColumns& c);
void generic_distance(const ChunkColumns& c, float* dist);
/// The particles' move; velocity frames about `axis` (vertical; a beam's runs to its target).
void generic_move(const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m, Vec3 axis);
/// The velocity frame about `axis` (a unit vector): its outward fallback, sphere or cylinder
/// as the settings say (never a sphere in the plane).
kernels::Frame frame_about(const EffectSettings& s, Vec3 axis, bool plane);

// --- beam (fx/class_beam.cpp) ---
const ClassInfo& beam_info();
void beam_place(const EffectSettings& s, Rng& rng, const OwnerColumns& c);
void beam_distance(const EffectSettings& s, const ChunkColumns& c, float* dist);
void beam_move(const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m);

// --- plane (fx/class_plane.cpp) ---
const ClassInfo& plane_info();
void plane_place(const EffectSettings& s, Rng& rng, const OwnerColumns& c);
void plane_distance(const ChunkColumns& c, float* dist);
void plane_move(const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m);

// --- trail (fx/class_trail.cpp; its ring of trail points is fx/class_trail.h) ---
const ClassInfo& trail_info();

}  // namespace neatfx::fx
