// The GLSL 4.3 back end: a compute shader stepping particles (passes emit, commit, update over a
// buffer of particle records and a list of free slots; the contract is glsl:: in
// shader/generate.h) and the network kernel over sample arrays.
#include <string>

#include "fx/system.h"
#include "shader/backends.h"
#include "shader/generate.h"
#include "shader/literal.h"
#include "shader/network.h"

namespace neatfx::shader {

namespace {

std::string n(int x) { return std::to_string(x); }

void buffers(Writer& w) {
    w.line("layout(local_size_x = " + n(glsl::kLocalSize) + ") in;");
    w.line("// One particle: position (system space, units) + size (units), colour + alpha,");
    w.line("// velocity (units/s, before S) + age (s), then time to live (s), random constant, alive 0/1.");
    w.line("struct Particle { vec4 pos_size; vec4 colour; vec4 vel_age; vec4 life; };");
    w.line("layout(std430, binding = " + n(glsl::kParticleBinding) + ") buffer Particles { Particle particles[]; };");
    w.line("layout(std430, binding = " + n(glsl::kFreeBinding) + ") buffer Free { uint free_count; uint free_slots[]; };");
    w.line("uniform int u_pass;        // " + n(glsl::kPassEmit) + " emit, " + n(glsl::kPassCommit) +
           " commit, " + n(glsl::kPassUpdate) + " update");
    w.line("uniform uint u_capacity;   // particle records");
    w.line("uniform uint u_emit;       // particles due this step (emit and commit)");
    w.line("uniform uint u_serial;     // spawn number of the first of them: seeds its draws");
    w.line("uniform float u_time;      // seconds since the effect started, at this step");
}

}  // namespace

void write_record_update(Writer& w, Settings& s, const fx::Effect& effect, const net::Program& program,
                         const std::string& pos_size, const std::string& vel_age, const std::string& life) {
    w.line("vec3 p = " + pos_size + ".xyz;");
    w.line("float age = " + vel_age + ".w;");
    w.line("float ttl = " + life + ".x;");
    w.line("float rnd = " + life + ".y;");
    w.line("float time = u_time;");
    w.line("float dt = " + literal(static_cast<float>(fx::kFixedStep), "the fixed step") + ";");
    write_update(w, s, effect, program);
    w.line("age += dt;");
}

std::string generate_glsl(const fx::Effect& effect, uint32_t seed) {
    const net::Program program = effect_program(effect);
    Settings s{&effect.settings, false, {}};
    Writer body{Dialect::Glsl, {}, 1};
    body.line("uint i = gl_GlobalInvocationID.x;");
    body.line("if (u_pass == " + n(glsl::kPassEmit) + ") {");
    body.depth = 2;
    body.line("if (i >= u_emit || i >= free_count) return;");
    body.line("uint slot = free_slots[free_count - 1u - i];");
    body.line("uint rng = " + uint_literal(seed) + " ^ (u_serial + i);");
    write_hash(body, "rng");
    write_spawn(body, s, effect, "rng");
    body.line("particles[slot] = Particle(vec4(p, " + s.get("particle_size") +
              "), vec4(0.0, 0.0, 0.0, 1.0), vec4(0.0), vec4(ttl, rnd, 1.0, 0.0));");
    body.line("return;");
    body.depth = 1;
    body.line("}");
    body.line("if (u_pass == " + n(glsl::kPassCommit) + ") {");
    body.line("    if (i == 0u) free_count -= min(u_emit, free_count);");
    body.line("    return;");
    body.line("}");
    body.line("if (i >= u_capacity || particles[i].life.z < 0.5) return;");
    body.line("Particle q = particles[i];");
    write_record_update(body, s, effect, program, "q.pos_size", "q.vel_age", "q.life");
    body.line("if (age < ttl) {");
    body.line("    particles[i] = Particle(vec4(p, size), colour, vec4(v, age), q.life);");
    body.line("} else {  // dies: hidden, and its slot is free for the next emission");
    body.line("    particles[i] = Particle(vec4(p, 0.0), vec4(0.0), vec4(v, age), vec4(ttl, rnd, 0.0, 0.0));");
    body.line("    free_slots[atomicAdd(free_count, 1u)] = i;");
    body.line("}");

    Writer w{Dialect::Glsl, {}, 0};
    w.line("#version 430");
    w.text += file_header(effect, "neatfx particle step: GLSL 4.3 compute shader (bindings and passes: shader/generate.h, glsl::)", s);
    buffers(w);
    w.line("void main() {");
    w.text += body.text;
    w.line("}");
    return w.text;
}

std::string glsl_network_kernel(const net::Program& program) {
    Writer w{Dialect::Glsl, {}, 0};
    w.line("#version 430");
    w.line("// neatfx: the generated network over arrays of samples (the equivalence test).");
    w.line("layout(local_size_x = " + n(glsl::kLocalSize) + ") in;");
    w.line("layout(std430, binding = 0) readonly buffer Inputs { float inputs[]; };");
    w.line("layout(std430, binding = 1) writeonly buffer Outputs { float outputs[]; };");
    w.line("uniform uint u_count;");
    w.line("void main() {");
    w.depth = 1;
    w.line("uint i = gl_GlobalInvocationID.x;");
    w.line("if (i >= u_count) return;");
    std::vector<std::string> in;
    for (uint32_t k = 0; k < program.num_inputs; ++k)
        in.push_back("inputs[i * " + std::to_string(program.num_inputs) + "u + " + std::to_string(k) + "u]");
    const std::vector<std::string> out = write_network(w, program, in);
    for (size_t k = 0; k < out.size(); ++k)
        w.line("outputs[i * " + std::to_string(out.size()) + "u + " + std::to_string(k) + "u] = " + out[k] + ";");
    w.depth = 0;
    w.line("}");
    return w.text;
}

}  // namespace neatfx::shader
