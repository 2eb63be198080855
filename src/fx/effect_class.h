// The effect classes as the rest of neatfx sees them: each class's description (ClassInfo: its
// geometry, its owners, what engines can do with it) and the questions whose answer is the
// class's. fx/effect_class.cpp is the one switch on EffectClass; each class's answers are in its
// own file, fx/class_<name>.cpp (docs/architecture.md, "Adding an effect class").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fx/layout.h"
#include "fx/settings.h"
#include "fx/vec3.h"

namespace neatfx::fx {

/// What a class's elements are drawn as: the renderer, the clip splat, the descriptor and the
/// C API's read-back act on this, never on the class.
enum class Geometry : uint8_t {
    Particles,  ///< every element a camera-facing billboard (generic, trail)
    Curves,     ///< every owner a curve through its elements, drawn as a ribbon (beam)
    Quads,      ///< every owner a quad of its four corner elements (plane)
};

/// A class's description: plain data, one per class, from its class file.
struct ClassInfo {
    EffectClass cls = EffectClass::Generic;
    std::string_view name;  ///< in files and on the command line ("generic")
    std::string_view help;  ///< one sentence for designers
    std::string_view noun;  ///< what the editor's words call one ("beam"); "" = named by its motion
    Geometry geometry = Geometry::Particles;
    /// Owners are emitted by the rate and bursts up to max_particles; false: a fixed number is
    /// born at once and each is reborn in place when it dies (beam).
    bool emits = true;
    bool trails = false;  ///< every particle drops trail points behind it (fx/class_trail.h)
    /// Moves in the xz plane: no Py input and no y velocity output, a fixed rise instead (plane).
    bool planar = false;
    Input distance = Input::Dc;  ///< the distance input: Dc (to the centre) or Dt (to the beam target)
    /// What the generated code (shader/: the GPU compute step, the engines) cannot express, ""
    /// when it runs the class whole. The WebGL page runs coupled elements (curves, quads) itself.
    std::string_view engine_refusal;
    /// With an engine_refusal: a back end that draws trails itself runs the head particles.
    bool engine_heads = false;
};

/// Every class, in enum order (a new class is added here and to the dispatcher's switches).
inline constexpr std::array<EffectClass, kEffectClassCount> kEffectClasses = {
    EffectClass::Generic, EffectClass::Beam, EffectClass::Plane, EffectClass::Trail};

/// The description of `cls`; throws std::out_of_range for a value with no class file.
const ClassInfo& class_info(EffectClass cls);

/// Network lanes per owner: 1 (a particle), control_points (a beam) or 4 (a quad's corners).
size_t elements_per_owner(EffectClass cls, const EffectSettings& s);
/// Most owners alive at once: max_particles, or beams_per_system.
size_t owner_capacity(EffectClass cls, const EffectSettings& s);
/// Sets the owner count of a class that does not emit (beams_per_system); emitting classes are
/// thinned through their emission instead (evo::thinned_effect).
void set_fixed_owners(EffectClass cls, EffectSettings& s, uint32_t owners);
/// Where a camera given no target looks, system space: the origin, or a beam's midpoint.
Vec3 view_centre(EffectClass cls, const EffectSettings& s);

}  // namespace neatfx::fx
