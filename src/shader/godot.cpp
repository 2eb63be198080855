// The Godot back ends: one particles shader generator for Godot 3's Particles node (spawn on
// RESTART in vertex()) and Godot 4's GPUParticles3D (spawn in start(), step in process()), state in
// TRANSFORM, COLOR and CUSTOM; the draw passes of both and Godot 3's preview tone pass. Settings
// become shader parameters with the schema's ranges, tunable in the inspector.
#include <cmath>
#include <string>

#include "shader/backends.h"
#include "shader/generate.h"
#include "shader/literal.h"

namespace neatfx::shader {

std::string godot_emission_problem(const fx::EffectSettings& s, std::string_view engine, std::string_view node) {
    const bool stream = s.emission_rate > 0.0f, bursts = s.burst_count > 0;
    if (stream && bursts)
        return "a stream and bursts at once (emission_rate and burst_count): " + std::string(engine) + "'s " +
               std::string(node) + " emits evenly or all at once, not both";
    if (!stream && !bursts) return "the effect emits nothing (emission_rate 0, burst_count 0)";
    if (bursts && s.burst_interval > 0.0f && s.burst_interval < s.ttl_max)
        return "bursts closer than the longest life (burst_interval < ttl_max): " + std::string(engine) +
               " restarts every particle of a burst at the next one";
    return {};
}

namespace {

/// The spawn of one particle: its draws seeded by nfx_seed and the particle's NUMBER, its state in
/// CUSTOM (unused, age, time to live, random constant) and its position `position` (an lvalue).
void write_godot_spawn(Writer& w, Settings& s, const fx::Effect& effect, const std::string& position) {
    w.line("uint rng = uint(nfx_seed) ^ NUMBER;");
    write_hash(w, "rng");
    write_spawn(w, s, effect, "rng");
    w.line("CUSTOM = vec4(0.0, 0.0, ttl, rnd);  // unused, age (s), time to live (s), random constant");
    w.line(position + " = origin + p;");
}

/// One step of a live particle from its TRANSFORM and CUSTOM: the network, the update rule, the
/// age, ACTIVE, VELOCITY, COLOR and TRANSFORM (scaled by the size, zero once dead).
void write_godot_step(Writer& w, Settings& s, const fx::Effect& effect, const net::Program& program) {
    w.line("vec3 p = TRANSFORM[3].xyz - origin;");
    w.line("float age = CUSTOM.y;");
    w.line("float ttl = CUSTOM.z;");
    w.line("float rnd = CUSTOM.w;");
    w.line("float time = nfx_effect_time;");
    w.line("float dt = DELTA;");
    write_update(w, s, effect, program);
    w.line("CUSTOM.y = age + dt;");
    w.line("ACTIVE = CUSTOM.y < ttl;  // a particle that dies now is not drawn");
    w.line("VELOCITY = v * " + s.get("speed_scale") + ";");
    w.line("COLOR = colour;");
    w.line("float shown = ACTIVE ? size : 0.0;");
    w.line("TRANSFORM = mat4(vec4(shown, 0.0, 0.0, 0.0), vec4(0.0, shown, 0.0, 0.0), "
           "vec4(0.0, 0.0, shown, 0.0), vec4(origin + p, 1.0));");
}

/// `x = ...;`: the sRGB colour x (a vec3 variable) as linear light, the exact sRGB curve.
std::string srgb_to_linear(const std::string& x) {
    return x + " = mix(" + x + " / 12.92, pow((" + x + " + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), " + x + "));";
}

const char* const kOrigin = "vec3 origin = EMISSION_TRANSFORM[3].xyz;  // the node's position: particles stay in the world";

/// The file: header, shader type, render mode, the settings read as uniforms with the schema's
/// ranges, the seed and the effect time, then `functions`.
std::string godot_file(const fx::Effect& effect, uint32_t seed, const Settings& s, const std::string& what,
                       const std::string& params_panel, const std::string& functions) {
    Writer w{Dialect::Godot, {}, 0};
    w.text += file_header(effect, what, s);
    w.line("shader_type particles;");
    w.line("render_mode disable_velocity, disable_force;  // neatfx moves the particles itself");
    w.line("");
    w.line("// Settings: the effect's values; tune them in the material's " + params_panel + ".");
    for (const fx::SettingField* f : s.used) {
        const std::string key(f->key);
        w.line("uniform float " + parameter_name(*f) + " : hint_range(" + literal(float(f->lo), key) + ", " +
               literal(float(f->hi), key) + ") = " + literal(float(fx::field_value(effect.settings, *f)), key) +
               ";  // " + std::string(f->label) + (f->unit.empty() ? "" : ", " + std::string(f->unit)));
    }
    w.line("uniform int nfx_seed = " + std::to_string(seed % 2147483648u) + ";  // seeds every particle's draws");
    w.line("uniform float nfx_effect_time = 0.0;  // seconds since the effect started (input T; effect.gd sets it)");
    w.line("");
    return w.text + functions;
}

}  // namespace

std::string generate_godot(const fx::Effect& effect, uint32_t seed) {
    const net::Program program = effect_program(effect);
    Settings s{&effect.settings, true, {}};
    Writer w{Dialect::Godot, {}, 0};
    w.line("void vertex() {");
    w.depth = 1;
    w.line(kOrigin);
    w.line("if (RESTART) {");
    w.depth = 2;
    write_godot_spawn(w, s, effect, "TRANSFORM[3].xyz");
    w.depth = 1;
    w.line("}");
    write_godot_step(w, s, effect, program);
    w.depth = 0;
    w.line("}");
    return godot_file(effect, seed, s, "neatfx particles shader for Godot 3 (GLES3): a Particles node's process material",
                      "Shader Params", w.text);
}

std::string generate_godot4(const fx::Effect& effect, uint32_t seed) {
    const net::Program program = effect_program(effect);
    Settings s{&effect.settings, true, {}};
    Writer w{Dialect::Godot, {}, 0};
    w.line("// A new particle: placed in the generation shape (unless emit_particle() gave its position).");
    w.line("void start() {");
    w.depth = 1;
    w.line(kOrigin);
    w.line("vec3 given = TRANSFORM[3].xyz;");
    write_godot_spawn(w, s, effect, "TRANSFORM[3].xyz");
    w.line("if (!RESTART_POSITION) {");
    w.line("    TRANSFORM[3].xyz = given;");
    w.line("}");
    w.depth = 0;
    w.line("}");
    w.line("");
    w.line("// Every frame: neatfx's step of a live particle.");
    w.line("void process() {");
    w.depth = 1;
    w.line(kOrigin);
    write_godot_step(w, s, effect, program);
    w.depth = 0;
    w.line("}");
    return godot_file(effect, seed, s,
                      "neatfx particles shader for Godot 4: a GPUParticles3D node's process material (.gdshader)",
                      "Shader Parameters", w.text);
}

std::string godot_draw_shader(fx::BlendMode blend) {
    Writer w{Dialect::Godot, {}, 0};
    w.line("// neatfx draw pass for Godot 3: camera-facing billboards, sized by the particle transform.");
    w.line("// Generated by neatfx (neatfx export godot); do not edit.");
    w.line("shader_type spatial;");
    w.line(std::string("render_mode ") + (blend == fx::BlendMode::Additive ? "blend_add" : "blend_mix") +
           ", unshaded, depth_draw_never, cull_disabled, shadows_disabled;");
    w.line("uniform sampler2D glow;  // the particle texture, straight alpha");
    w.line("uniform bool display_colours = false;  // true: keep neatfx's display colours (a viewport that keeps 3D linear)");
    w.line("");
    w.line("void vertex() {");
    w.line("    MODELVIEW_MATRIX = INV_CAMERA_MATRIX * mat4(CAMERA_MATRIX[0], CAMERA_MATRIX[1], CAMERA_MATRIX[2], WORLD_MATRIX[3]);");
    w.line("    MODELVIEW_MATRIX = MODELVIEW_MATRIX * mat4(vec4(length(WORLD_MATRIX[0].xyz), 0.0, 0.0, 0.0), "
           "vec4(0.0, length(WORLD_MATRIX[1].xyz), 0.0, 0.0), vec4(0.0, 0.0, length(WORLD_MATRIX[2].xyz), 0.0), "
           "vec4(0.0, 0.0, 0.0, 1.0));");
    w.line("}");
    w.line("");
    w.line("void fragment() {");
    w.line("    vec4 t = texture(glow, UV);");
    w.line("    vec3 rgb = t.rgb * COLOR.rgb;");
    w.line("    if (!display_colours) {  // neatfx colours are sRGB; Godot blends linear light");
    w.line("        " + srgb_to_linear("rgb"));
    w.line("    }");
    w.line("    ALBEDO = rgb;");
    w.line("    ALPHA = t.a * COLOR.a;");
    w.line("}");
    return w.text;
}

std::string godot4_draw_shader(fx::BlendMode blend, bool trail) {
    Writer w{Dialect::Godot, {}, 0};
    w.line(trail ? "// neatfx draw pass for Godot 4: the trail ribbons of a GPUParticles3D with trails (a RibbonTrailMesh)."
                 : "// neatfx draw pass for Godot 4: camera-facing billboards, sized by the particle transform.");
    w.line("// Generated by neatfx (neatfx export godot4); do not edit.");
    w.line("shader_type spatial;");
    w.line(std::string("render_mode ") + (blend == fx::BlendMode::Additive ? "blend_add" : "blend_mix") +
           ", unshaded, depth_draw_never, cull_disabled, shadows_disabled" + (trail ? ", particle_trails;" : ";"));
    w.line("uniform sampler2D glow : source_color, filter_linear, repeat_disable;  // the particle texture, straight alpha");
    if (trail) {
        w.line("// The ribbon's UV.y runs along the trail; neatfx fades a trail point's size and alpha with its age.");
        w.line("uniform bool nfx_tail_at_uv0 = true;  // which end of the ribbon is the oldest");
    }
    w.line("");
    if (!trail) {  // a ribbon is laid along the particle's history by particle_trails, never billboarded
        w.line("void vertex() {");
        w.line("    MODELVIEW_MATRIX = VIEW_MATRIX * mat4(INV_VIEW_MATRIX[0], INV_VIEW_MATRIX[1], INV_VIEW_MATRIX[2], MODEL_MATRIX[3]);");
        w.line("    MODELVIEW_MATRIX = MODELVIEW_MATRIX * mat4(vec4(length(MODEL_MATRIX[0].xyz), 0.0, 0.0, 0.0), "
               "vec4(0.0, length(MODEL_MATRIX[1].xyz), 0.0, 0.0), vec4(0.0, 0.0, length(MODEL_MATRIX[2].xyz), 0.0), "
               "vec4(0.0, 0.0, 0.0, 1.0));");
        w.line("    MODELVIEW_NORMAL_MATRIX = mat3(MODELVIEW_MATRIX);");
        w.line("}");
        w.line("");
    }
    w.line("void fragment() {");
    if (trail) {
        w.line("    float left = nfx_tail_at_uv0 ? UV.y : 1.0 - UV.y;  // 1 at the particle, 0 at the tail");
        w.line("    vec4 t = texture(glow, vec2(UV.x, 0.5));  // across the ribbon: the texture's middle row");
        w.line("    t.a *= left;");
    } else {
        w.line("    vec4 t = texture(glow, UV);");
    }
    w.line("    vec3 rgb = COLOR.rgb;  // neatfx colours are sRGB; Godot blends linear light (source_color: the texture too)");
    w.line("    " + srgb_to_linear("rgb"));
    w.line("    ALBEDO = t.rgb * rgb;");
    w.line("    ALPHA = t.a * COLOR.a;");
    w.line("}");
    return w.text;
}

std::string godot_tone_shader(float knee, bool tone_map, fx::Vec3 background) {
    Writer w{Dialect::Godot, {}, 0};
    w.line("// neatfx preview: shows the effect's HDR viewport as neatfx does.");
    w.line("// Generated by neatfx (neatfx export godot); do not edit.");
    w.line("shader_type canvas_item;");
    w.line("");
    w.line("void fragment() {");
    w.line("    vec3 background = vec3(" + literal(background.x, "background") + ", " +
           literal(background.y, "background") + ", " + literal(background.z, "background") + ");");
    w.line("    vec4 c = texture(TEXTURE, UV);");
    if (tone_map) {
        const std::string k = literal(knee, "tone knee");
        w.line("    // neatfx's tone curve (render/renderer.h): the largest channel m becomes m up to the knee,");
        w.line("    // then k + (1 - k)(1 - e^{-(m - k)/(1 - k)}), the hue kept; the light adds to the background.");
        w.line("    float m = max(c.r, max(c.g, c.b));");
        w.line("    float t = m <= " + k + " ? m : " + k + " + (1.0 - " + k + ") * (1.0 - exp(-(m - " + k +
               ") / (1.0 - " + k + ")));");
        w.line("    vec3 rgb = m > 0.0 ? c.rgb * (t / m) : vec3(0.0);");
        w.line("    COLOR = vec4(background + rgb, 1.0);");
    } else {
        w.line("    COLOR = vec4(c.rgb, 1.0);  // alpha blending: drawn over the background, no tone curve");
    }
    w.line("}");
    return w.text;
}

}  // namespace neatfx::shader
