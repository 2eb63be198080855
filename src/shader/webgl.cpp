// The WebGL 2 back end: one element's step as a GLSL ES 3.00 vertex shader for transform feedback
// (WebGL 2 has no compute shaders): the record in, the next record out, spawning into a ring of
// slots (the contract is webgl:: in shader/generate.h; the page that runs it is web/preview.js).
// Trail particles are stepped alike (the page keeps their trail points), beam control points and
// plane corners one vertex each, a corner reading its quad's centre from the records' texture.
#include <string>

#include "fx/effect_class.h"
#include "shader/backends.h"
#include "shader/generate.h"
#include "shader/literal.h"

namespace neatfx::shader {

std::string generate_webgl(const fx::Effect& effect, uint32_t seed) {
    const net::Program program = effect_program(effect);
    Settings s{&effect.settings, false, {}};
    const fx::Geometry geometry = fx::class_info(effect.cls).geometry;
    Writer body{Dialect::GlslEs, {}, 1};
    if (geometry == fx::Geometry::Particles) {
        body.line("uint i = uint(gl_VertexID);");
    } else {
        const std::string E = uint_literal(static_cast<uint32_t>(fx::elements_per_owner(effect.cls, effect.settings)));
        body.line("uint i = uint(gl_VertexID) / " + E + ", k = uint(gl_VertexID) % " + E + ";  // the owner, its element");
    }
    body.line("vec4 pos_size = a_pos_size, colour_in = a_colour, vel_age = a_vel_age, life_in = a_life;");
    if (geometry == fx::Geometry::Quads) {  // fx/class_plane.cpp, plane_distance: from the corners before the step
        body.line("vec4 c0 = corner(i, 0u), c1 = corner(i, 1u), c2 = corner(i, 2u), c3 = corner(i, 3u);");
        body.line("float quad_cx = ((c0.x + c1.x) + (c2.x + c3.x)) * 0.25;");
        body.line("float quad_cz = ((c0.z + c1.z) + (c2.z + c3.z)) * 0.25;");
    }
    body.line("uint offset = (i + u_capacity - u_emit_start) % u_capacity;");
    body.line("if (offset < u_emit && life_in.z < 0.5) {  // a free slot of this step's emission");
    body.depth = 2;
    body.line("uint rng = " + uint_literal(seed) + " ^ (u_serial + offset);");
    write_hash(body, "rng");
    write_spawn(body, s, effect, "rng");
    if (geometry == fx::Geometry::Quads) {
        body.line("quad_cx = centre.x;  // the newborn quad's centre");
        body.line("quad_cz = centre.z;");
    }
    body.line("pos_size = vec4(p, " + s.get("particle_size") + ");");
    body.line("colour_in = vec4(0.0, 0.0, 0.0, 1.0);");
    body.line("vel_age = vec4(0.0);");
    body.line("life_in = vec4(ttl, rnd, 1.0, u_time);  // .w: the spawn time marks whose trail points are whose");
    body.depth = 1;
    body.line("}");
    body.line("o_pos_size = pos_size;");
    body.line("o_colour = colour_in;");
    body.line("o_vel_age = vel_age;");
    body.line("o_life = life_in;");
    body.line("gl_Position = vec4(0.0);");
    body.line("gl_PointSize = 1.0;");
    body.line("if (life_in.z < 0.5) return;  // a free slot stays as it is");
    write_record_update(body, s, effect, program, "pos_size", "vel_age", "life_in");
    body.line("if (age < ttl) {");
    body.line("    o_pos_size = vec4(p, size);");
    body.line("    o_colour = colour;");
    body.line("    o_vel_age = vec4(v, age);");
    body.line("} else {  // dies: hidden, and its slot is free for a later emission");
    body.line("    o_pos_size = vec4(p, 0.0);");
    body.line("    o_colour = vec4(0.0);");
    body.line("    o_vel_age = vec4(v, age);");
    body.line("    o_life = vec4(ttl, rnd, 0.0, 0.0);");
    body.line("}");

    Writer w{Dialect::GlslEs, {}, 0};
    w.line("#version 300 es");
    w.text += file_header(effect, "neatfx particle step: GLSL ES 3.00 vertex shader for WebGL 2 transform feedback "
                                  "(attributes, outputs and uniforms: shader/generate.h, webgl::)", s);
    w.line("precision highp float;");
    w.line("precision highp int;");
    w.line("// One particle record, as GLSL's: position (system space, units) + size (units), colour + alpha,");
    w.line("// velocity (units/s, before S) + age (s), then time to live (s), random constant, alive 0/1.");
    for (int k = 0; k < 4; ++k) w.line(std::string("in vec4 ") + webgl::kAttributes[k] + ";");
    for (int k = 0; k < 4; ++k) w.line(std::string("out vec4 ") + webgl::kOutputs[k] + ";");
    w.line("uniform uint u_capacity;    // owners (slots in the ring): particles, beams or quads");
    w.line("uniform uint u_emit_start;  // the slot of the first owner due this step");
    w.line("uniform uint u_emit;        // owners due this step");
    w.line("uniform uint u_serial;      // spawn number of the first of them: seeds its draws");
    w.line("uniform float u_time;       // seconds since the effect started, at this step");
    if (geometry == fx::Geometry::Quads) {
        const std::string width = std::to_string(webgl::kRecordTextureWidth);
        w.line(std::string("uniform highp sampler2D ") + webgl::kRecordTexture + ";  // the records before this step, " +
               width + " texels a row, 4 a record");
        w.line("vec4 corner(uint quad, uint c) {  // position + size of corner c of `quad`");
        w.line("    int texel = int((quad * 4u + c) * 4u);");
        w.line(std::string("    return texelFetch(") + webgl::kRecordTexture + ", ivec2(texel % " + width + ", texel / " +
               width + "), 0);");
        w.line("}");
    }
    w.line("void main() {");
    w.text += body.text;
    w.line("}");
    return w.text;
}

}  // namespace neatfx::shader
