// The Godot 3 scene export (export/godot.h): the generated shaders (shader/), the texture, the
// two scenes and the project file, written as text in Godot's own format (format=2).
#include "export/godot.h"

#include <algorithm>
#include <cmath>

#include "export/godot_scene.h"
#include "render/framing.h"
#include "render/image.h"
#include "render/renderer.h"
#include "shader/generate.h"

namespace neatfx::exports {

namespace {

std::string num(float x) { return scene_number(x); }

std::string vec3_text(const glm::vec3& v) { return num(v.x) + ", " + num(v.y) + ", " + num(v.z); }

/// Godot's Transform(): the basis by rows, then the origin. A camera at `eye` looking at
/// `target` (its -Z), y up.
std::string camera_transform(const render::OrbitCamera& cam) {
    const glm::vec3 eye = cam.eye();
    const glm::vec3 z = glm::normalize(eye - cam.target);
    const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), z));
    const glm::vec3 y = glm::cross(z, x);
    return "Transform( " + num(x.x) + ", " + num(y.x) + ", " + num(z.x) + ", " + num(x.y) + ", " + num(y.y) +
           ", " + num(z.y) + ", " + num(x.z) + ", " + num(y.z) + ", " + num(z.z) + ", " + vec3_text(eye) + " )";
}

std::string effect_scene(const fx::CheckedEffect& effect, bool has_script) {
    const fx::EffectSettings& s = effect->settings;
    const GodotEmission e = godot_emission(s);
    const float r = godot_reach(s);
    std::string t = "[gd_scene load_steps=" + std::to_string(has_script ? 7 : 6) + " format=2]\n\n";
    t += "[ext_resource path=\"nfx_particles.shader\" type=\"Shader\" id=1]\n";
    t += "[ext_resource path=\"nfx_draw.shader\" type=\"Shader\" id=2]\n";
    t += "[ext_resource path=\"particle.tres\" type=\"Texture\" id=3]\n";
    if (has_script) t += "[ext_resource path=\"effect.gd\" type=\"Script\" id=4]\n";
    t += "\n[sub_resource type=\"ShaderMaterial\" id=1]\nshader = ExtResource( 1 )\n";
    t += "\n[sub_resource type=\"ShaderMaterial\" id=2]\nshader = ExtResource( 2 )\nshader_param/glow = ExtResource( 3 )\n";
    t += "\n[sub_resource type=\"QuadMesh\" id=3]\nmaterial = SubResource( 2 )\n";
    t += "\n[node name=\"Effect\" type=\"Particles\"]\n";
    t += "amount = " + std::to_string(e.amount) + "\n";
    t += "lifetime = " + num(e.lifetime) + "\n";
    if (e.one_shot) t += "one_shot = true\n";
    if (e.explosiveness > 0.0f) t += "explosiveness = " + num(e.explosiveness) + "\n";
    t += "fixed_fps = 60\n";  // neatfx steps 1/60 s
    t += "visibility_aabb = AABB( " + num(-r) + ", " + num(-r) + ", " + num(-r) + ", " + num(2 * r) + ", " +
         num(2 * r) + ", " + num(2 * r) + " )\n";
    t += "local_coords = false\n";  // particles stay where they were born when the node moves
    if (s.blend == fx::BlendMode::Alpha) t += "draw_order = 2\n";  // back to front
    t += "process_material = SubResource( 1 )\n";
    t += "draw_pass_1 = SubResource( 3 )\n";
    if (has_script) t += "script = ExtResource( 4 )\n";
    return t;
}

std::string preview_scene(const fx::CheckedEffect& effect, const GodotRequest& q, const render::OrbitCamera& cam) {
    const bool additive = effect->settings.blend == fx::BlendMode::Additive;
    const glm::vec3 clear = additive ? glm::vec3(0.0f) : q.background;  // additive: light over it
    std::string t = "[gd_scene load_steps=10 format=2]\n\n";
    t += "[ext_resource path=\"effect.tscn\" type=\"PackedScene\" id=1]\n";
    t += "[ext_resource path=\"nfx_draw.shader\" type=\"Shader\" id=2]\n";
    t += "[ext_resource path=\"particle.tres\" type=\"Texture\" id=3]\n";
    t += "[ext_resource path=\"nfx_preview.shader\" type=\"Shader\" id=4]\n";
    t += "\n[sub_resource type=\"ShaderMaterial\" id=1]\nshader = ExtResource( 2 )\n"
         "shader_param/glow = ExtResource( 3 )\nshader_param/display_colours = true\n";
    t += "\n[sub_resource type=\"QuadMesh\" id=2]\nmaterial = SubResource( 1 )\n";
    t += "\n[sub_resource type=\"Environment\" id=3]\nbackground_mode = 1\nbackground_color = Color( " +
         vec3_text(clear) + ", 1 )\nambient_light_color = Color( 0, 0, 0, 1 )\ntonemap_mode = 0\n";
    t += "\n[sub_resource type=\"ViewportTexture\" id=4]\nresource_local_to_scene = true\nviewport_path = NodePath(\"View\")\n";
    t += "\n[sub_resource type=\"ShaderMaterial\" id=5]\nresource_local_to_scene = true\nshader = ExtResource( 4 )\n";
    t += "\n[node name=\"Preview\" type=\"Node\"]\n";
    t += "\n[node name=\"View\" type=\"Viewport\" parent=\".\"]\n";
    t += "size = Vector2( " + std::to_string(q.width) + ", " + std::to_string(q.height) + " )\n";
    t += "own_world = true\nmsaa = 2\nhdr = true\nkeep_3d_linear = true\nrender_target_v_flip = true\n"
         "render_target_update_mode = 3\n";
    t += "\n[node name=\"Camera\" type=\"Camera\" parent=\"View\"]\n";
    t += "transform = " + camera_transform(cam) + "\n";
    t += "environment = SubResource( 3 )\ncurrent = true\n";
    t += "fov = " + num(cam.fov_deg) + "\nnear = " + num(cam.near_plane) + "\nfar = " + num(cam.far_plane) + "\n";
    t += "\n[node name=\"Effect\" parent=\"View\" instance=ExtResource( 1 )]\ndraw_pass_1 = SubResource( 2 )\n";
    t += "\n[node name=\"Shown\" type=\"TextureRect\" parent=\".\"]\n";
    t += "material = SubResource( 5 )\nanchor_right = 1.0\nanchor_bottom = 1.0\ntexture = SubResource( 4 )\nexpand = true\n";
    return t;
}

std::string project_file(const GodotRequest& q) {
    std::string t = "; neatfx: a Godot 3 project that shows the exported effect as neatfx renders it.\n";
    t += "config_version=4\n\n[application]\n\nconfig/name=\"neatfx effect\"\nrun/main_scene=\"res://preview.tscn\"\n\n";
    t += "[display]\n\nwindow/size/width=" + std::to_string(q.width) + "\nwindow/size/height=" +
         std::to_string(q.height) + "\n\n";
    t += "[rendering]\n\nquality/driver/driver_name=\"GLES3\"\nquality/driver/fallback_to_gles2=false\n"
         "environment/default_clear_color=Color( 0, 0, 0, 1 )\n";
    return t;
}

/// particle.tres: the texture as a Godot ImageTexture resource in text, straight alpha, filtered
/// with mipmaps; a text resource needs no import step, so the scene opens as it is.
std::string texture_resource(const render::Image& image) {
    std::string t = "[gd_resource type=\"ImageTexture\" load_steps=2 format=2]\n\n";
    t += "[sub_resource type=\"Image\" id=1]\ndata = {\n\"data\": PoolByteArray( " + scene_bytes(image) + " ),\n\"format\": \"RGBA8\",\n\"height\": " + std::to_string(image.height) +
         ",\n\"mipmaps\": false,\n\"width\": " + std::to_string(image.width) + "\n}\n\n";
    t += "[resource]\nflags = 5\nimage = SubResource( 1 )\nsize = Vector2( " + std::to_string(image.width) + ", " +
         std::to_string(image.height) + " )\n";
    return t;
}

/// effect.gd: keeps the shader's nfx_effect_time (input T) as the seconds since the node started.
std::string time_script() {
    return "# neatfx: input T, seconds since the effect started. Generated by neatfx; do not edit.\n"
           "extends Particles\n\nvar effect_time = 0.0\n\n"
           "func _process(delta):\n"
           "\teffect_time += delta\n"
           "\tprocess_material.set_shader_param(\"nfx_effect_time\", effect_time)\n";
}

std::string readme(const fx::CheckedEffect& effect, bool has_script) {
    std::string t = "# A neatfx effect for Godot 3\n\n";
    t += "Generated by `neatfx export godot` from a " + std::string(fx::class_name(effect->cls)) +
         " effect. Godot 3.2 or later, GLES3 renderer (GPU particles).\n\n";
    t += "## Drop it into a project\n\n";
    t += "1. Copy this folder into your project (for example to `res://effects/fire/`). The scenes\n"
         "   refer to their files by relative paths, so the folder can live anywhere.\n"
         "2. Instance `effect.tscn` wherever the effect should play (drag it into a scene, or\n"
         "   `add_child(load(\"res://effects/fire/effect.tscn\").instance())`).\n\n";
    t += "The root of `effect.tscn` is a `Particles` node. Its process material holds\n"
         "`nfx_particles.shader`, the effect's network and update rule as generated code: every\n"
         "particle keeps reacting to its position relative to the node, as in neatfx. The\n"
         "settings are shader parameters (Process Material > Shader Param), with neatfx's ranges.\n"
         "Changing `nfx_ttl_max` or the emission needs the node's Amount and Lifetime to follow\n"
         "(Amount / Lifetime is the emission rate; Lifetime must be at least the longest life).\n\n";
    t += readme_node_paragraphs(has_script);
    t += "## Colours and light\n\n"
         "neatfx colours are display (sRGB) colours; the draw pass (`nfx_draw.shader`) turns them\n"
         "into linear light as Godot expects. neatfx adds additive light in HDR and compresses it\n"
         "with a soft knee above 0.6; in your project Godot's own Environment tone mapping applies\n"
         "instead, so dense areas may look brighter than in neatfx. `preview.tscn` shows the\n"
         "effect exactly as neatfx does: a Viewport that keeps 3D light linear, the same camera,\n"
         "and neatfx's tone curve in `nfx_preview.shader`. Open this folder as a project and run it\n"
         "to see it (`godot3 --path .`).\n";
    return t;
}

}  // namespace

render::OrbitCamera godot_camera(const fx::CheckedEffect& effect, const GodotRequest& q) {
    render::OrbitCamera cam = render::view_camera(effect, q.camera, q.seed, render::kDefaultFovDeg,
                                                  float(q.width) / float(std::max(q.height, 1)));
    cam.far_plane = std::max(1000.0f, cam.distance * 4.0f);
    return cam;
}

GodotResult export_godot(const fx::CheckedEffect& effect, const GodotRequest& q) {
    if (q.width < 16 || q.height < 16 || q.width > 8192 || q.height > 8192) {
        GodotResult r;
        r.error = "the preview size must be 16..8192 pixels a side";
        return r;
    }
    return export_scene(effect, shader::Backend::Godot, q, [&] {
        SceneFiles files;
        const bool t_input = fx::effect_layout(effect.get()).has(fx::Input::T);
        files.emplace_back("nfx_particles.shader", shader::generate(effect, shader::Backend::Godot, q.seed));
        files.emplace_back("nfx_draw.shader", shader::godot_draw_shader(effect->settings.blend));
        const bool additive = effect->settings.blend == fx::BlendMode::Additive;
        files.emplace_back("nfx_preview.shader",
                           shader::godot_tone_shader(render::kToneKnee, additive,
                                                     {q.background.x, q.background.y, q.background.z}));
        files.emplace_back("effect.tscn", effect_scene(effect, t_input));
        if (t_input) files.emplace_back("effect.gd", time_script());
        files.emplace_back("preview.tscn", preview_scene(effect, q, godot_camera(effect, q)));
        files.emplace_back("project.godot", project_file(q));
        files.emplace_back("README.md", readme(effect, t_input));
        return files;
    }, texture_resource);
}

}  // namespace neatfx::exports
