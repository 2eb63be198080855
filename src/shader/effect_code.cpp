// The shared parts of generated effect code (shader/effect_code.h), line for line the update of
// fx/system_update.cpp and the classes' moves (fx/class_generic.cpp, class_beam.cpp,
// class_plane.cpp) for one element and the spawn of fx/system.cpp, the classes' births and
// fx/shapes.cpp.
#include "shader/effect_code.h"

#include <algorithm>
#include <array>

#include "fx/effect_class.h"
#include "net/activation.h"
#include "shader/literal.h"
#include "shader/network.h"

namespace neatfx::shader {

using fx::Input;
using fx::Output;

std::string Settings::get(std::string_view key) {
    const fx::SettingField* f = fx::find_setting(key);
    if (f == nullptr || f->type != fx::FieldType::Number)
        throw GenerateError("the generator reads an unknown number setting \"" + std::string(key) + "\"");
    if (std::find(used.begin(), used.end(), f) == used.end()) used.push_back(f);
    if (named) return parameter_name(*f);
    return literal(static_cast<float>(fx::field_value(*values, *f)), "settings." + std::string(key));
}

std::string parameter_name(const fx::SettingField& field) { return "nfx_" + identifier(field.key); }

std::string parameter_comment(const fx::SettingField& field, const fx::EffectSettings& values) {
    const std::string key(field.key);
    std::string c = key + " = " + literal(static_cast<float>(fx::field_value(values, field)), key);
    if (!field.unit.empty()) c += " " + std::string(field.unit);
    return c + " (" + literal(static_cast<float>(field.lo), key) + ".." +
           literal(static_cast<float>(field.hi), key) + "): " + std::string(field.label);
}

net::Program effect_program(const fx::Effect& effect) {
    return net::compile(effect.genome, fx::effect_layout(effect).io_names());
}

std::string unsupported_effect(const fx::Effect& effect, bool trail_heads, bool coupled) {
    const fx::ClassInfo& info = fx::class_info(effect.cls);
    const bool runs = (info.engine_heads && trail_heads) || (coupled && info.geometry != fx::Geometry::Particles);
    if (!info.engine_refusal.empty() && !runs) return std::string(info.engine_refusal);
    if (effect_program(effect).num_state_slots > 0)
        return "recurrent connections (per-particle network state)";
    return {};
}

void write_hash(Writer& w, const std::string& state) {
    const std::string k = uint_literal(73244475u), s16 = uint_literal(16);
    w.line(state + " = ((" + state + " >> " + s16 + ") ^ " + state + ") * " + k + ";");
    w.line(state + " = ((" + state + " >> " + s16 + ") ^ " + state + ") * " + k + ";");
    w.line(state + " = (" + state + " >> " + s16 + ") ^ " + state + ";");
}

void write_random(Writer& w, const std::string& out, const std::string& state) {
    write_hash(w, state);
    w.line("float " + out + " = float(" + state + " >> " + uint_literal(8) + ") * " +
           literal(1.0f / 16777216.0f, "2^-24") + ";");
}

namespace {

/// Writes `v3 p` (system space; `p` names it) drawn from the generation shape, as fx/shapes.cpp samples it.
void write_shape(Writer& w, Settings& s, const fx::Effect& effect, const std::string& state, const std::string& p) {
    const std::string v3 = w.vec(3);
    const std::string two_pi = literal(6.2831853f, "2 pi"), third = literal(1.0f / 3.0f, "1/3");
    const std::string sx = s.get("shape_size.x"), sy = s.get("shape_size.y"), sz = s.get("shape_size.z");
    auto draws = [&](int n) {
        for (int k = 0; k < n; ++k) write_random(w, "u_s" + std::to_string(k), state);
    };
    auto direction = [&] {  // uniform on the unit sphere (Archimedes), as fx/shapes.cpp
        w.line("float dir_z = u_s0 * 2.0 - 1.0;");
        w.line("float dir_phi = " + two_pi + " * u_s1;");
        w.line("float dir_r = sqrt(max(0.0, 1.0 - dir_z * dir_z));");
        w.line(v3 + " dir = " + v3 + "(dir_r * cos(dir_phi), dir_r * sin(dir_phi), dir_z);");
    };
    w.line("// generation shape: " + std::string(fx::shape_name(effect.settings.shape)));
    switch (effect.settings.shape) {
        case fx::Shape::Point: w.line(v3 + " " + p + " = " + v3 + "(0.0, 0.0, 0.0);"); break;
        case fx::Shape::Sphere:
            draws(3);
            direction();
            w.line(v3 + " " + p + " = dir * (" + sx + " * pow(u_s2, " + third + "));");
            break;
        case fx::Shape::SphereSurface:
            draws(2);
            direction();
            w.line(v3 + " " + p + " = dir * " + sx + ";");
            break;
        case fx::Shape::Box:
            draws(3);
            w.line(v3 + " " + p + " = " + v3 + "(" + sx + " * (u_s0 * 2.0 - 1.0), " + sy + " * (u_s1 * 2.0 - 1.0), " +
                   sz + " * (u_s2 * 2.0 - 1.0));");
            break;
        case fx::Shape::Disk:
            draws(2);
            w.line("float disk_r = " + sx + " * sqrt(u_s0);");
            w.line("float disk_phi = " + two_pi + " * u_s1;");
            w.line(v3 + " " + p + " = " + v3 + "(disk_r * cos(disk_phi), 0.0, disk_r * sin(disk_phi));");
            break;
        case fx::Shape::Ring:
            draws(1);
            w.line("float ring_phi = " + two_pi + " * u_s0;");
            w.line(v3 + " " + p + " = " + v3 + "(" + sx + " * cos(ring_phi), 0.0, " + sx + " * sin(ring_phi));");
            break;
        case fx::Shape::Line:
            draws(1);
            w.line(v3 + " " + p + " = " + v3 + "(" + sx + ", " + sy + ", " + sz + ") * (u_s0 * 2.0 - 1.0);");
            break;
        case fx::Shape::Cone:
            draws(3);
            w.line("float cone_h = pow(u_s0, " + third + ");");
            w.line("float cone_r = " + sx + " * cone_h * sqrt(u_s1);");
            w.line("float cone_phi = " + two_pi + " * u_s2;");
            w.line(v3 + " " + p + " = " + v3 + "(cone_r * cos(cone_phi), " + sy + " * cone_h, cone_r * sin(cone_phi));");
            break;
    }
}

}  // namespace

void write_spawn(Writer& w, Settings& s, const fx::Effect& effect, const std::string& state) {
    const std::string v3 = w.vec(3);
    write_random(w, "u_ttl", state);
    const std::string ttl_min = s.get("ttl_min"), ttl_max = s.get("ttl_max");
    w.line("float ttl = " + ttl_min + " + (" + ttl_max + " - " + ttl_min + ") * u_ttl;");
    write_random(w, "u_rnd", state);
    w.line("float rnd = u_rnd * 2.0 - 1.0;");
    switch (fx::class_info(effect.cls).geometry) {
        case fx::Geometry::Particles: write_shape(w, s, effect, state, "p"); break;
        case fx::Geometry::Curves: {
            // fx/class_beam.cpp, beam_place: evenly along system -> target, each point jittered by
            // the shape (its own draws: the owner's state mixed with k), the ends pinned.
            const uint32_t E = effect.settings.control_points;
            w.line(state + " ^= k * " + uint_literal(668265261u) + ";");
            write_hash(w, state);
            write_shape(w, s, effect, state, "jitter");
            w.line("float line_t = float(k) / " + literal(static_cast<float>(E - 1), "control_points - 1") + ";");
            w.line(v3 + " p = " + v3 + "(" + s.get("beam_target.x") + ", " + s.get("beam_target.y") + ", " +
                   s.get("beam_target.z") + ") * line_t;");
            if (effect.settings.beam_pin_ends)
                w.line("if (k != " + uint_literal(0) + " && k != " + uint_literal(E - 1) + ") p += jitter;  // the ends are pinned");
            else
                w.line("p += jitter;");
            break;
        }
        case fx::Geometry::Quads: {
            // fx/class_plane.cpp, plane_place: a square of side quad_size in the xz plane around
            // `centre`, corners counter-clockwise seen from +y.
            write_shape(w, s, effect, state, "centre");
            w.line("float half_side = 0.5 * " + s.get("quad_size") + ";");
            w.line(v3 + " p = centre + " + v3 + "(k < " + uint_literal(2) + " ? -half_side : half_side, 0.0, (k == " + uint_literal(1) + " || k == " +
                   uint_literal(2) + ") ? half_side : -half_side);");
            break;
        }
    }
}

namespace {

/// Writes the network's input T from `time` (seconds since the effect started) as fx::time_input
/// defines it, and returns the expression to feed: a new float `time_in`, the loop phase, or
/// `time` itself when the effect's time runs since the start.
std::string write_time_input(Writer& w, Settings& s, const fx::Effect& effect) {
    if (effect.settings.time_mode == fx::TimeMode::SinceStart) return "time";
    // fx::time_input: sin(2 pi (time mod P) / P), the mod written with floor (GLSL and Godot's
    // mod and HLSL's fmod differ for negative numbers; time is never negative).
    const std::string period = s.get("loop_period");
    w.line("// input T: the loop phase, sin(2 pi (time mod P) / P) for the loop period P (fx::time_input)");
    w.line("float loop_time = time - " + period + " * floor(time / " + period + ");");
    w.line("float time_in = sin(" + literal(6.2831853f, "2 pi") + " * loop_time / " + period + ");");
    return "time_in";
}

}  // namespace

void write_update(Writer& w, Settings& s, const fx::Effect& effect, const net::Program& program) {
    const fx::NetworkLayout layout = fx::effect_layout(effect);
    const fx::ClassInfo& info = fx::class_info(effect.cls);
    const std::string v3 = w.vec(3), v4 = w.vec(4);
    std::vector<std::string> inputs;
    for (const Input port : layout.inputs) {
        switch (port) {
            case Input::Px: inputs.push_back("p.x"); break;
            case Input::Py: inputs.push_back("p.y"); break;
            case Input::Pz: inputs.push_back("p.z"); break;
            case Input::Dc:  // a plane corner: from its quad's centre, in the xz plane (fx/class_plane.cpp)
                inputs.push_back(info.planar ? "length(" + w.vec(2) + "(p.x - quad_cx, p.z - quad_cz))" : "length(p)");
                break;
            case Input::Dt:
            {
                const std::string tx = s.get("beam_target.x"), ty = s.get("beam_target.y"), tz = s.get("beam_target.z");
                inputs.push_back("length(p - " + v3 + "(" + tx + ", " + ty + ", " + tz + "))");
            }
                break;
            case Input::Age: inputs.push_back("age / ttl"); break;
            case Input::Rnd: inputs.push_back("rnd"); break;
            case Input::T: inputs.push_back(write_time_input(w, s, effect)); break;
        }
    }
    w.line("// the network: " + std::to_string(program.nodes.size()) + " computed nodes, " +
           std::to_string(program.num_edges()) + " connections");
    const std::vector<std::string> outs = write_network(w, program, inputs);
    std::array<std::string, fx::kOutputCount> o;
    for (size_t k = 0; k < layout.outputs.size(); ++k) o[static_cast<size_t>(layout.outputs[k])] = outs[k];

    // f bounds an output: tanh when the output activation can leave [-1, 1], else a clamp.
    const bool squash = !net::within_unit(effect.genome.output_activation);
    w.line(std::string("// bounded outputs: f = ") + (squash ? "tanh" : "clamp to [-1, 1]") + ", NaN -> 0");
    auto bound = [&](Output port, const std::string& name) {
        const std::string x = nan_to_zero(o[static_cast<size_t>(port)]);
        if (squash) write_tanh(w, name, x, name + "_");
        else w.line("float " + name + " = clamp(" + x + ", -1.0, 1.0);");
    };
    const std::string ms = s.get("max_speed");
    w.line("float st = " + s.get("speed_scale") + " * dt;");
    const bool cartesian = effect.settings.velocity_frame == fx::VelocityFrame::Cartesian;
    auto frame = [&](const std::string& fallback) {  // out_dir and around about `axis` (kernels::frame)
        w.line(v3 + " radial = p - axis * dot(p, axis);");
        w.line("float radial_len = length(radial);");
        w.line(v3 + " out_dir = radial_len > 1.0e-06 ? radial * (1.0 / radial_len) : " + fallback + ";");
        w.line(v3 + " around = cross(axis, out_dir);");
    };
    if (info.planar) {  // fx/class_plane.cpp, plane_move: x and z from the network, y rises
        if (cartesian) {
            bound(Output::Vx, "f_vx");
            bound(Output::Vz, "f_vz");
            w.line(v3 + " v = " + v3 + "(f_vx * " + ms + ", 0.0, f_vz * " + ms + ");");
        } else {  // (out, around) about the vertical axis, in the quads' plane (never a sphere)
            bound(Output::Vr, "f_first");
            bound(Output::Vt, "f_around");
            w.line(v3 + " axis = " + v3 + "(0.0, 1.0, 0.0);");
            frame(v3 + "(1.0, 0.0, 0.0)");
            w.line(v3 + " v = out_dir * (f_first * " + ms + ") + around * (f_around * " + ms + ");");
        }
        w.line("p.x += st * v.x;");
        w.line("p.z += st * v.z;");
        const std::string rise = s.get("rise_speed");
        if (layout.has(Output::Vy)) {  // output_rise: the network lifts each corner too (warped quads)
            bound(Output::Vy, "f_vy");
            w.line("v.y = f_vy * " + ms + ";");
            w.line("p.y += st * v.y;");
            w.line("v.y += " + rise + ";");
        } else {
            w.line("v.y = " + rise + ";");
        }
        w.line("p.y += st * " + rise + ";  // the fixed rise: the corners of a quad keep one y");
    } else if (cartesian) {
        bound(Output::Vx, "f_vx");
        bound(Output::Vy, "f_vy");
        bound(Output::Vz, "f_vz");
        w.line(v3 + " v = " + v3 + "(f_vx * " + ms + ", f_vy * " + ms + ", f_vz * " + ms + ");");
        w.line("p += st * v;");
    } else {  // (out, along, around) -> x, y, z about the frame's axis
        const bool sphere = effect.settings.velocity_frame == fx::VelocityFrame::Sphere;
        bound(sphere ? Output::Vs : Output::Vr, "f_first");
        bound(Output::Va, "f_along");
        bound(Output::Vt, "f_around");
        std::string fallback = v3 + "(1.0, 0.0, 0.0)";
        if (info.geometry == fx::Geometry::Curves) {
            // fx/class_beam.cpp, beam_move: the axis runs to the target; fx/class_generic.cpp,
            // frame_about: the outward fallback on the axis.
            w.line(v3 + " beam_to = " + v3 + "(" + s.get("beam_target.x") + ", " + s.get("beam_target.y") + ", " +
                   s.get("beam_target.z") + ");");
            w.line("float beam_len = length(beam_to);");
            w.line(v3 + " axis = beam_len > 1.0e-06 ? beam_to * (1.0 / beam_len) : " + v3 + "(0.0, 1.0, 0.0);");
            w.line(v3 + " fallback = abs(axis.y) < 0.9 ? cross(axis, " + v3 + "(0.0, 1.0, 0.0)) : " + fallback + ";");
            fallback = "fallback";
        } else {
            w.line(v3 + " axis = " + v3 + "(0.0, 1.0, 0.0);");
        }
        frame(fallback);
        if (sphere) {
            w.line("float centre_len = length(p);");
            w.line(v3 + " first = centre_len > 1.0e-06 ? p * (1.0 / centre_len) : axis;");
        } else {
            w.line(v3 + " first = out_dir;");
        }
        w.line(v3 + " v = first * (f_first * " + ms + ") + axis * (f_along * " + ms + ") + around * (f_around * " + ms + ");");
        w.line("p += st * v;");
    }
    w.line("// gravity: V.y -= g * age");
    w.line("float fall = " + s.get("gravity") + " * age;");
    w.line("v.y -= fall;");
    w.line("p.y -= st * fall;");
    if (info.geometry == fx::Geometry::Curves && effect.settings.beam_pin_ends) {  // beam_move: held after the move
        const std::string last = uint_literal(effect.settings.control_points - 1);
        w.line("if (k == " + uint_literal(0) + ") { p = " + v3 + "(0.0, 0.0, 0.0); v = " + v3 + "(0.0, 0.0, 0.0); }");
        w.line("if (k == " + last + ") { p = " + v3 + "(" + s.get("beam_target.x") + ", " + s.get("beam_target.y") +
               ", " + s.get("beam_target.z") + "); v = " + v3 + "(0.0, 0.0, 0.0); }");
    }
    bound(Output::R, "f_r");
    bound(Output::G, "f_g");
    bound(Output::B, "f_b");
    const std::string ps = s.get("particle_size");
    if (layout.has(Output::Size)) {
        bound(Output::Size, "f_size");
        w.line("float size = " + ps + " * (1.0 + f_size);");
    } else {
        w.line("float size = " + ps + ";");
    }
    if (layout.has(Output::A)) {
        bound(Output::A, "f_a");
        w.line("float alpha = (f_a + 1.0) * 0.5;");
    } else {
        w.line("float alpha = 1.0;");
    }
    w.line("// life curves: smoothstep fade in and out, size linear from size_start to size_end");
    const std::string fi = s.get("fade_in"), fo = s.get("fade_out");
    w.line("float life = clamp(age / ttl, 0.0, 1.0);");
    w.line("float fade = 1.0;");
    w.line("if (" + fi + " > 0.0 && life < " + fi + ") {");
    w.line("    float fade_x = life / " + fi + ";");
    w.line("    fade *= fade_x * fade_x * (3.0 - 2.0 * fade_x);");
    w.line("}");
    w.line("if (" + fo + " > 0.0 && life > 1.0 - " + fo + ") {");
    w.line("    float fade_x = (1.0 - life) / " + fo + ";");
    w.line("    fade *= fade_x * fade_x * (3.0 - 2.0 * fade_x);");
    w.line("}");
    const std::string size_start = s.get("size_start"), size_end = s.get("size_end");
    w.line("size *= " + size_start + " + (" + size_end + " - " + size_start + ") * life;");
    w.line(v4 + " colour = " + v4 + "((f_r + 1.0) * 0.5, (f_g + 1.0) * 0.5, (f_b + 1.0) * 0.5, alpha * fade);");
}

}  // namespace neatfx::shader
