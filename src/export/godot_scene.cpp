// The parts of the Godot scene exports that both versions share (export/godot_scene.h).
#include "export/godot_scene.h"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "io/atomic_write.h"
#include "render/texture.h"
#include "shader/literal.h"

namespace neatfx::exports {

GodotEmission godot_emission(const fx::EffectSettings& s) {
    GodotEmission e;
    if (s.emission_rate > 0.0f) {
        const double want = std::ceil(static_cast<double>(s.emission_rate) * s.ttl_max);
        e.amount = static_cast<uint32_t>(std::clamp(want, 1.0, static_cast<double>(s.max_particles)));
        e.lifetime = static_cast<float>(e.amount / static_cast<double>(s.emission_rate));
    } else {
        e.amount = std::max<uint32_t>(1, std::min(s.burst_count, s.max_particles));
        e.explosiveness = 1.0f;
        e.one_shot = s.burst_interval <= 0.0f;
        e.lifetime = e.one_shot ? s.ttl_max : s.burst_interval;
    }
    return e;
}

float godot_reach(const fx::EffectSettings& s) {
    const float shape = std::max({s.shape_size.x, s.shape_size.y, s.shape_size.z}) * 1.7321f;
    const float move = s.speed_scale * (s.max_speed * 1.7321f * s.ttl_max + 0.5f * std::fabs(s.gravity) * s.ttl_max * s.ttl_max);
    return shape + move + s.particle_size * std::max(s.size_start, s.size_end) * 2.0f + 0.5f;
}

std::string scene_number(float x) { return shader::literal(x, "a scene value"); }

std::string scene_bytes(const render::Image& image) {
    std::string t;
    t.reserve(image.rgba.size() * 4);
    for (size_t i = 0; i < image.rgba.size(); ++i) {
        if (i > 0) t += ", ";
        t += std::to_string(image.rgba[i]);
    }
    return t;
}

std::string readme_node_paragraphs(bool has_script) {
    std::string t;
    t += "Moving the node moves the emitter; particles already born stay where they are\n"
         "(`local_coords` is off). The node's rotation and scale are ignored: neatfx effects are\n"
         "y-up in world units. `nfx_seed` varies the random draws between copies.\n\n";
    if (has_script)
        t += "The network reads the time since the effect started; `effect.gd` on the node keeps\n"
             "the shader's `nfx_effect_time` up to date. Keep the script on the node.\n\n";
    return t;
}

GodotResult export_scene(const fx::CheckedEffect& effect, shader::Backend backend, const GodotSceneRequest& q,
                         const std::function<SceneFiles()>& make_files,
                         std::string (*texture_resource)(const render::Image&)) {
    GodotResult r;
    if (std::string why = shader::unsupported(effect, backend); !why.empty()) {
        r.error = why;
        return r;
    }
    SceneFiles files;
    try {
        files = make_files();
    } catch (const shader::GenerateError& e) {
        r.error = e.what();
        return r;
    }
    std::string warning;
    std::filesystem::path texture;
    if (!effect->settings.texture.empty()) texture = q.texture_dir / effect->settings.texture;
    const render::Image image = render::load_texture_image(texture, &warning);
    if (!warning.empty()) r.warnings.push_back(warning);
    files.emplace_back("particle.tres", texture_resource(image));

    std::error_code ec;
    std::filesystem::create_directory(q.folder, ec);
    if (!std::filesystem::is_directory(q.folder, ec)) {
        r.error = q.folder.string() + ": not a folder and cannot be made";
        return r;
    }
    for (const auto& [name, bytes] : files) {
        const std::filesystem::path path = q.folder / name;
        if (std::string err = io::write_file_atomic(path, bytes); !err.empty()) {
            r.error = err;
            return r;
        }
        r.files.push_back(path.string());
    }
    return r;
}

}  // namespace neatfx::exports
