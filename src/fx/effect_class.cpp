// The dispatcher: the one switch on EffectClass. Each function hands its question to the class's
// file (fx/class_generic.cpp, class_beam.cpp, class_plane.cpp, class_trail.cpp), as Box2D's
// b2SolveJoint hands a joint to revolute_joint.c and the others. Called once per system, chunk
// or owner, never per element.
#include "fx/effect_class.h"

#include <stdexcept>
#include <string>

#include "fx/class_step.h"

namespace neatfx::fx {

namespace {

[[noreturn]] void no_class(EffectClass cls) {
    throw std::out_of_range("fx: no class file for effect class " + std::to_string(static_cast<int>(cls)));
}

}  // namespace

const ClassInfo& class_info(EffectClass cls) {
    switch (cls) {
        case EffectClass::Generic: return generic_info();
        case EffectClass::Beam: return beam_info();
        case EffectClass::Plane: return plane_info();
        case EffectClass::Trail: return trail_info();
    }
    no_class(cls);
}

size_t elements_per_owner(EffectClass cls, const EffectSettings& s) {
    switch (cls) {
        case EffectClass::Generic:
        case EffectClass::Trail: return 1;
        case EffectClass::Beam: return s.control_points;
        case EffectClass::Plane: return 4;
    }
    no_class(cls);
}

size_t owner_capacity(EffectClass cls, const EffectSettings& s) {
    return class_info(cls).emits ? size_t{s.max_particles} : size_t{s.beams_per_system};
}

void set_fixed_owners(EffectClass cls, EffectSettings& s, uint32_t owners) {
    if (!class_info(cls).emits) s.beams_per_system = owners;
}

Vec3 view_centre(EffectClass cls, const EffectSettings& s) {
    return class_info(cls).geometry == Geometry::Curves ? s.beam_target * 0.5f : Vec3{};
}

void place_owner(EffectClass cls, const EffectSettings& s, Rng& rng, const OwnerColumns& c) {
    switch (cls) {
        case EffectClass::Generic:
        case EffectClass::Trail: return generic_place(s, rng, c);
        case EffectClass::Beam: return beam_place(s, rng, c);
        case EffectClass::Plane: return plane_place(s, rng, c);
    }
    no_class(cls);
}

void chunk_distance(EffectClass cls, const EffectSettings& s, const ChunkColumns& c, float* dist) {
    switch (cls) {
        case EffectClass::Generic:
        case EffectClass::Trail: return generic_distance(c, dist);
        case EffectClass::Beam: return beam_distance(s, c, dist);
        case EffectClass::Plane: return plane_distance(c, dist);
    }
    no_class(cls);
}

void chunk_move(EffectClass cls, const EffectSettings& s, const ChunkColumns& c, const ChunkMotion& m) {
    switch (cls) {
        case EffectClass::Generic:
        case EffectClass::Trail: return generic_move(s, c, m, {0.0f, 1.0f, 0.0f});
        case EffectClass::Beam: return beam_move(s, c, m);
        case EffectClass::Plane: return plane_move(s, c, m);
    }
    no_class(cls);
}

}  // namespace neatfx::fx
