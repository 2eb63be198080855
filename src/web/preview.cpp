// The preview data of an effect (web/preview.h).
#include "web/preview.h"

#include <algorithm>
#include <iterator>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "fx/effect_class.h"
#include "fx/settings_schema.h"
#include "fx/system.h"
#include "render/framing.h"
#include "render/geometry.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "render/shaders.h"
#include "shader/generate.h"

namespace neatfx::web {

namespace {

/// The renderer's GLSL 3.30 core shaders (render/shaders.h, their one home) as GLSL ES 3.00:
/// the same code, only the version line and the default precisions differ.
std::string as_glsl_es(const char* source) {
    std::string s(source);
    const std::string from = "#version 330 core\n";
    const size_t at = s.find(from);
    if (at == std::string::npos) throw shader::GenerateError("a renderer shader does not start with " + from);
    s.replace(at, from.size(), "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n");
    return s.substr(at);
}

/// Trail points (fx::System::trail_point) as billboards: the renderer's billboard of
/// render/shaders.cpp, fed from a trail row (a copy of the records at a drop) instead of the live
/// records, and drawn only where the slot still holds the particle that dropped it (the same spawn
/// time, life.w). Size and alpha fall with the row's age as the CPU's do.
const char* const kTrailVertexShader = R"glsl(#version 300 es
precision highp float;
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec4 t_pos_size;  // the slot's record when the row was dropped
layout(location = 2) in vec4 t_colour;
layout(location = 3) in vec4 t_life;
layout(location = 4) in vec4 c_life;      // the slot's record now
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_origin;
uniform float u_left;        // max(0, 1 - the row's age / the trail's life)
uniform float u_trail_size;  // settings.trail_size: a trail point's size at its drop, of the particle's
out vec3 v_uvq;
out vec4 v_colour;
void main() {
    bool same = c_life.z > 0.5 && t_life.z > 0.5 && c_life.w == t_life.w;
    float size = same ? t_pos_size.w * u_trail_size * u_left : 0.0;
    vec3 right = vec3(u_view[0][0], u_view[1][0], u_view[2][0]);
    vec3 up = vec3(u_view[0][1], u_view[1][1], u_view[2][1]);
    vec3 world = u_origin + t_pos_size.xyz + (right * a_corner.x + up * a_corner.y) * size;
    gl_Position = u_proj * u_view * vec4(world, 1.0);
    v_uvq = vec3(a_corner + 0.5, 1.0);
    v_colour = vec4(t_colour.rgb, same ? t_colour.a * u_left : 0.0);
}
)glsl";

nlohmann::json matrix(const glm::mat4& m) {
    const float* f = glm::value_ptr(m);  // column-major, as uniformMatrix4fv takes it
    return nlohmann::json(std::vector<float>(f, f + 16));
}

}  // namespace

Preview make_preview(const fx::CheckedEffect& effect, const PreviewOptions& options) {
    Preview out;
    out.width = std::clamp(options.width, 16, 4096);
    out.height = std::clamp(options.height, 16, 4096);
    out.unsupported = shader::unsupported(effect, shader::Backend::WebGl);
    if (!out.unsupported.empty()) return out;
    const fx::EffectSettings& s = effect->settings;
    const float aspect = float(out.width) / float(out.height);
    const render::OrbitCamera camera = render::auto_frame(effect, options.seed, render::kDefaultFovDeg, aspect);
    const bool single_burst = fx::class_info(effect->cls).emits && s.emission_rate <= 0.0f &&
                              (s.burst_count == 0 || s.burst_interval <= 0.0f);

    nlohmann::json d;
    d["width"] = out.width;
    d["height"] = out.height;
    d["step_seconds"] = fx::kFixedStep;
    d["max_steps_per_frame"] = fx::kMaxStepsPerCall;
    const fx::ClassInfo& info = fx::class_info(effect->cls);
    const bool trail = info.trails;
    const uint32_t rows = trail ? s.trail_length : 0;  // trail rows of `capacity` records each
    // Owners (particles, beams or quads) of E element records each.
    const auto E = static_cast<uint32_t>(fx::elements_per_owner(effect->cls, s));
    const auto owners = static_cast<uint32_t>(fx::owner_capacity(effect->cls, s));
    const uint32_t capacity = std::min({owners, kMaxPreviewParticles / E, kMaxPreviewRecords / (E * (rows + 1))});
    d["capacity"] = capacity;
    d["capped"] = capacity < owners;
    d["owners"] = info.noun.empty() ? "particles" : std::string(info.noun) + "s";  // for the page's note
    d["elements"] = E;
    d["emits"] = info.emits;
    // The step's attributes (shader::webgl::, one vec4 each of the interleaved record) and, for
    // plane corners, the width of the records' texture.
    nlohmann::json attributes = nlohmann::json::array();
    for (int k = 0; k < 4; ++k)
        attributes.push_back({{"name", shader::webgl::kAttributes[k]}, {"offset", 16 * k}});
    d["step"] = {{"attributes", attributes},
                 {"texture", info.geometry == fx::Geometry::Quads ? shader::webgl::kRecordTexture : ""},
                 {"texture_width", shader::webgl::kRecordTextureWidth}};
    static constexpr const char* kGeometry[] = {"particles", "curves", "quads"};
    d["geometry"] = kGeometry[static_cast<size_t>(info.geometry)];
    if (info.geometry == fx::Geometry::Curves) {  // render::build_beams as neatfx render draws them
        const render::RenderStyle style;
        d["beam"] = {{"curve", fx::beam_curve_names()[static_cast<size_t>(s.beam_curve)]},
                     {"segments", style.beam_segments},
                     {"width", render::beam_width(style, s)},
                     {"tip", render::kBeamTip}};
    }
    if (trail) {  // fx::System's trail: a ring of rows, one drop clock, the points' life
        d["trail"] = {{"length", s.trail_length}, {"interval", s.trail_interval}, {"size", s.trail_size},
                      {"life", fx::trail_life(s)}};
    }
    // fx::EmissionClock's inputs; the page runs the same clock (preview.js, EmissionClock); the
    // longest life bounds when a slot is free again.
    d["emission"] = {{"rate", s.emission_rate}, {"burst_count", s.burst_count}, {"burst_interval", s.burst_interval},
                     {"ttl_max", s.ttl_max}};
    // An effect that emits once starts again when its longest life is over, after a short pause.
    d["restart_seconds"] = single_burst ? double(s.ttl_max) + kRestartPause : 0.0;
    d["blend"] = s.blend == fx::BlendMode::Additive ? "additive" : "alpha";
    d["tone_knee"] = render::kToneKnee;
    const glm::vec4 bg = render::FrameOptions{}.background;  // the renders' default background
    d["background"] = {bg.r, bg.g, bg.b};
    const glm::vec3 eye = camera.eye();  // the ribbons face it
    d["eye"] = {eye.x, eye.y, eye.z};
    d["view"] = matrix(camera.view());
    d["projection"] = matrix(camera.projection(aspect));
    d["outputs"] = std::vector<std::string>(std::begin(shader::webgl::kOutputs), std::end(shader::webgl::kOutputs));
    d["shaders"] = {
        {"step", shader::generate(effect, shader::Backend::WebGl, options.seed)},
        {"billboard_vertex", as_glsl_es(render::kBillboardVertexShader)},
        {"mesh_vertex", as_glsl_es(render::kMeshVertexShader)},
        {"particle_fragment", as_glsl_es(render::kParticleFragmentShader)},
        {"tone_vertex", as_glsl_es(render::kToneMapVertexShader)},
        {"tone_fragment", as_glsl_es(render::kToneMapFragmentShader)},
        {"trail_vertex", kTrailVertexShader},
    };
    out.data_json = d.dump();
    return out;
}

}  // namespace neatfx::web
