// The preview data of an effect (web/preview.h).
#include "web/preview.h"

#include <algorithm>
#include <iterator>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "fx/system.h"
#include "render/framing.h"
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
    const bool single_burst = s.emission_rate <= 0.0f && (s.burst_count == 0 || s.burst_interval <= 0.0f);

    nlohmann::json d;
    d["width"] = out.width;
    d["height"] = out.height;
    d["step_seconds"] = fx::kFixedStep;
    d["max_steps_per_frame"] = fx::kMaxStepsPerCall;
    d["capacity"] = std::min(s.max_particles, kMaxPreviewParticles);
    d["capped"] = s.max_particles > kMaxPreviewParticles;
    // fx::EmissionClock's inputs; the page runs the same clock (preview.js, EmissionClock).
    d["emission"] = {{"rate", s.emission_rate}, {"burst_count", s.burst_count}, {"burst_interval", s.burst_interval}};
    // An effect that emits once starts again when its longest life is over, after a short pause.
    d["restart_seconds"] = single_burst ? double(s.ttl_max) + kRestartPause : 0.0;
    d["blend"] = s.blend == fx::BlendMode::Additive ? "additive" : "alpha";
    d["tone_knee"] = render::kToneKnee;
    const glm::vec4 bg = render::FrameOptions{}.background;  // the renders' default background
    d["background"] = {bg.r, bg.g, bg.b};
    d["view"] = matrix(camera.view());
    d["projection"] = matrix(camera.projection(aspect));
    d["attributes"] = std::vector<std::string>(std::begin(shader::webgl::kAttributes), std::end(shader::webgl::kAttributes));
    d["outputs"] = std::vector<std::string>(std::begin(shader::webgl::kOutputs), std::end(shader::webgl::kOutputs));
    d["shaders"] = {
        {"step", shader::generate(effect, shader::Backend::WebGl, options.seed)},
        {"billboard_vertex", as_glsl_es(render::kBillboardVertexShader)},
        {"particle_fragment", as_glsl_es(render::kParticleFragmentShader)},
        {"tone_vertex", as_glsl_es(render::kToneMapVertexShader)},
        {"tone_fragment", as_glsl_es(render::kToneMapFragmentShader)},
    };
    out.data_json = d.dump();
    return out;
}

}  // namespace neatfx::web
