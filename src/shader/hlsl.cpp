// The HLSL back ends: Unity VFX Graph Custom HLSL blocks (Init and Update functions over
// VFXAttributes) and Unreal Niagara Custom HLSL node bodies (spawn and update, on the node's
// pins). Both convert between the engine's axes and neatfx's (right-handed, y up) and turn the
// colours into linear light. docs/engines/vfxgraph.md and niagara.md say how to wire them.
#include <algorithm>
#include <string>

#include "shader/backends.h"
#include "shader/generate.h"
#include "shader/literal.h"

namespace neatfx::shader {

namespace {

/// The settings a body reads, as local constants at its top (HLSL has no nested functions, and
/// a Niagara node body is one block of statements).
std::string constants(const Settings& s, int depth) {
    Writer w{Dialect::Hlsl, {}, depth};
    for (const fx::SettingField* f : s.used)
        w.line("const float " + parameter_name(*f) + " = " +
               literal(float(fx::field_value(*s.values, *f)), std::string(f->key)) + ";  // " +
               std::string(f->label) + (f->unit.empty() ? "" : ", " + std::string(f->unit)));
    return w.text;
}

/// The random constant of particle `id` (uint expression), the same at every step.
void write_rnd(Writer& w, const std::string& id, uint32_t seed) {
    w.line("uint rnd_state = (" + uint_literal(seed) + " ^ " + id + ") ^ " + uint_literal(40503u) + ";");
    write_hash(w, "rnd_state");
    write_random(w, "u_rnd", "rnd_state");
    w.line("float rnd = u_rnd * 2.0 - 1.0;");
}

void write_linear(Writer& w, const std::string& out) {
    w.line("float3 " + out + " = lerp(colour.rgb / 12.92, pow((colour.rgb + 0.055) / 1.055, 2.4), "
           "step(0.04045, colour.rgb));  // sRGB -> linear light");
}

/// Where an engine keeps what neatfx's step reads: the particle's position relative to the system
/// in neatfx's axes, its age and time to live (s), its id (uint), the effect's time and the step (s).
struct EngineReads {
    std::string rel, p, age, ttl, id, time, dt;
};

/// Declares neatfx's p, age, ttl, rnd, time and dt from `r`, writes the step (shader::write_update)
/// and the colour in linear light as `linear_rgb`; the caller writes the results back.
void write_engine_step(Writer& w, Settings& s, const fx::Effect& effect, const net::Program& program, uint32_t seed,
                       const EngineReads& r) {
    w.line("float3 rel = " + r.rel + ";");
    w.line("float3 p = " + r.p + ";");
    w.line("float age = " + r.age + ";");
    w.line("float ttl = " + r.ttl + ";");
    write_rnd(w, r.id, seed);
    w.line("float time = " + r.time + ";");
    w.line("float dt = " + r.dt + ";");
    write_update(w, s, effect, program);
    write_linear(w, "linear_rgb");
}

/// A body and the constants it reads: `body` fills the writer from `depth` on.
template <class Body>
std::string with_constants(const fx::Effect& effect, Body body) {
    Settings s{&effect.settings, true, {}};
    Writer w{Dialect::Hlsl, {}, 1};
    body(w, s);
    return constants(s, 1) + w.text;
}

/// Adds the rows `s` read to `into`, each once.
void merge(Settings& into, const Settings& s) {
    for (const fx::SettingField* f : s.used)
        if (std::find(into.used.begin(), into.used.end(), f) == into.used.end()) into.used.push_back(f);
}

}  // namespace

std::string generate_vfxgraph(const fx::Effect& effect, uint32_t seed) {
    const net::Program program = effect_program(effect);
    Settings used{&effect.settings, true, {}};
    const std::string init = with_constants(effect, [&](Writer& w, Settings& s) {
        w.line("uint rng = " + uint_literal(seed) + " ^ attributes.particleId;");
        write_hash(w, "rng");
        write_spawn(w, s, effect, "rng");
        w.line("attributes.position = systemPosition + float3(p.x, p.y, -p.z);  // neatfx z points the other way");
        w.line("attributes.lifetime = ttl;");
        w.line("attributes.age = 0.0;");
        w.line("attributes.velocity = float3(0.0, 0.0, 0.0);");
        const std::string start = s.get("size_start");  // (one get per statement: the order
        const std::string base = s.get("particle_size");  // of first use is the comments' order)
        w.line("attributes.size = " + base + " * " + start + ";");
        w.line("attributes.alpha = 0.0;");
        merge(used, s);
    });
    const std::string update = with_constants(effect, [&](Writer& w, Settings& s) {
        write_engine_step(w, s, effect, program, seed,
                          {"attributes.position - systemPosition", "float3(rel.x, rel.y, -rel.z)", "attributes.age",
                           "attributes.lifetime", "attributes.particleId", "effectTime", "deltaTime"});
        w.line("attributes.position = systemPosition + float3(p.x, p.y, -p.z);");
        w.line("attributes.velocity = float3(v.x, v.y, -v.z) * " + s.get("speed_scale") + ";");
        w.line("attributes.color = linear_rgb;");
        w.line("attributes.alpha = colour.a;");
        w.line("attributes.size = size;");
        merge(used, s);
    });
    Writer w{Dialect::Hlsl, {}, 0};
    w.text += file_header(effect, "neatfx for Unity VFX Graph: Custom HLSL blocks (docs/engines/vfxgraph.md)", used);
    w.line("// Units: neatfx units are metres; neatfx is right-handed with y up, so z flips here.");
    w.line("// Age and death stay the Update context's (Age Particles, Reap Particles); turn its Update");
    w.line("// Position off: NeatfxUpdate moves the particles (P += S V T).");
    w.line("");
    w.line("/// neatfx spawn: a new particle in the generation shape around systemPosition, with its lifetime.");
    w.line("/// Use in the Initialize context.");
    w.line("void NeatfxInit(inout VFXAttributes attributes, in float3 systemPosition)");
    w.line("{");
    w.text += init;
    w.line("}");
    w.line("");
    w.line("/// neatfx step: the network and the update rule for one particle; deltaTime in seconds,");
    w.line("/// effectTime the seconds since the effect started (input T). Use in the Update context.");
    w.line("void NeatfxUpdate(inout VFXAttributes attributes, in float3 systemPosition, in float deltaTime, in float effectTime)");
    w.line("{");
    w.text += update;
    w.line("}");
    return w.text;
}

std::string generate_niagara(const fx::Effect& effect, uint32_t seed) {
    const net::Program program = effect_program(effect);
    Settings used{&effect.settings, true, {}};
    // Niagara positions: centimetres (UnitScale per neatfx unit), z up; neatfx: y up. Swapping
    // y and z also turns Unreal's left-handed axes into neatfx's right-handed ones.
    const std::string spawn = with_constants(effect, [&](Writer& w, Settings& s) {
        w.line("uint rng = " + uint_literal(seed) + " ^ asuint(UniqueID);");
        write_hash(w, "rng");
        write_spawn(w, s, effect, "rng");
        w.line("OutPosition = SystemPosition + float3(p.x, p.z, p.y) * UnitScale;");
        w.line("OutLifetime = ttl;");
        merge(used, s);
    });
    const std::string update = with_constants(effect, [&](Writer& w, Settings& s) {
        write_engine_step(w, s, effect, program, seed,
                          {"(Position - SystemPosition) / UnitScale", "float3(rel.x, rel.z, rel.y)", "Age", "Lifetime",
                           "asuint(UniqueID)", "EffectTime", "DeltaTime"});
        w.line("OutPosition = SystemPosition + float3(p.x, p.z, p.y) * UnitScale;");
        w.line("OutVelocity = float3(v.x, v.z, v.y) * (" + s.get("speed_scale") + " * UnitScale);");
        w.line("OutColor = float4(linear_rgb, colour.a);");
        w.line("OutSpriteSize = float2(size, size) * UnitScale;");
        merge(used, s);
    });
    Writer w{Dialect::Hlsl, {}, 0};
    w.text += file_header(effect, "neatfx for Unreal Niagara: Custom HLSL node bodies (docs/engines/niagara.md)", used);
    w.line("// Each function below is one Custom HLSL node of a scratch-pad module: make the node's");
    w.line("// inputs and outputs as the parameters say (same names and types), then paste the lines");
    w.line("// between BEGIN and END into it. The functions only exist so that the bodies compile here.");
    w.line("");
    w.line("// Particle Spawn module. UniqueID: Particles.UniqueID; SystemPosition: Engine.Owner.Position");
    w.line("// (zero in local space); UnitScale: centimetres per neatfx unit (100).");
    w.line("// Outputs to Particles.Position and Particles.Lifetime.");
    w.line("void NeatfxSpawn(in int UniqueID, in float3 SystemPosition, in float UnitScale, out float3 OutPosition, out float OutLifetime)");
    w.line("{");
    w.line("// BEGIN NeatfxSpawn");
    w.text += spawn;
    w.line("// END NeatfxSpawn");
    w.line("}");
    w.line("");
    w.line("// Particle Update module, before Solve Forces and Velocity (leave that out: this moves the");
    w.line("// particles). Inputs: Particles.Position, Particles.Age, Particles.Lifetime,");
    w.line("// Particles.UniqueID, Engine.Owner.Position, Engine.DeltaTime, Engine.Time (seconds since the");
    w.line("// effect started, input T), UnitScale. Outputs to Particles.Position, Particles.Velocity,");
    w.line("// Particles.Color and Particles.SpriteSize.");
    w.line("void NeatfxUpdate(in float3 Position, in float Age, in float Lifetime, in int UniqueID, in float3 SystemPosition, "
           "in float DeltaTime, in float EffectTime, in float UnitScale, out float3 OutPosition, out float3 OutVelocity, "
           "out float4 OutColor, out float2 OutSpriteSize)");
    w.line("{");
    w.line("// BEGIN NeatfxUpdate");
    w.text += update;
    w.line("// END NeatfxUpdate");
    w.line("}");
    return w.text;
}

}  // namespace neatfx::shader
