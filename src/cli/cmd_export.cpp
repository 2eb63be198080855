// `neatfx export glsl|vfxgraph|niagara FILE -o OUT` (one generated source file), `neatfx export
// godot FILE -o DIR` (a Godot 3 scene and its files) and `neatfx export godot4 FILE -o DIR` (a
// Godot 4 scene), `neatfx export webgl FILE -o DIR` (a standalone page with the live WebGL 2
// preview): the effect in a game engine, on the GPU or in a browser, its network still live. Back
// ends: src/shader/; the Godot scenes: src/export/godot.h, godot4.h; the page: src/web/assets.h.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/render_cli_util.h"
#include "export/godot.h"
#include "export/godot4.h"
#include "io/atomic_write.h"
#include "render/camera.h"
#include "shader/generate.h"
#include "web/assets.h"

namespace neatfx::cli {

namespace {

struct ExportOptions {
    std::string input, out;
    uint32_t seed = 1;
    std::string size = "512x512";
    std::string camera;
};

int run_single(shader::Backend backend, const ExportOptions& o) {
    const std::string cmd = "export " + std::string(shader::backend_name(backend));
    auto file = load_for_render(cmd.c_str(), o.input);
    if (!file) return 1;
    if (const std::string bad = check_output_path(o.out); !bad.empty()) return fail_with(cmd.c_str(), bad);
    try {
        const std::string source = shader::generate(file->effect, backend, o.seed);
        if (const std::string err = io::write_file_atomic(o.out, source); !err.empty())
            return fail_with(cmd.c_str(), err);
    } catch (const shader::GenerateError& e) {
        return fail_with(cmd.c_str(), o.input + ": " + e.what());
    }
    std::printf("wrote %s\n", o.out.c_str());
    return 0;
}

exports::GodotSceneRequest scene_request(const ExportOptions& o) {
    return {o.out, o.seed, std::filesystem::path(o.input).parent_path()};
}

/// Prints a scene export's warnings and files, or fails with its error.
int report(const char* cmd, const std::string& input, const exports::GodotResult& r) {
    for (const std::string& w : r.warnings) std::fprintf(stderr, "neatfx %s: warning: %s\n", cmd, w.c_str());
    if (!r.error.empty()) return fail_with(cmd, input + ": " + r.error);
    for (const std::string& f : r.files) std::printf("wrote %s\n", f.c_str());
    return 0;
}

int run_godot(const ExportOptions& o) {
    constexpr const char* kCmd = "export godot";
    auto file = load_for_render(kCmd, o.input);
    if (!file) return 1;
    exports::GodotRequest request;
    static_cast<exports::GodotSceneRequest&>(request) = scene_request(o);
    const auto size = parse_size(o.size);
    if (!size) return fail_with(kCmd, "--size \"" + o.size + "\": expected WxH, each side 1..8192 pixels");
    request.width = size->first;
    request.height = size->second;
    if (!o.camera.empty()) {
        request.camera = render::parse_camera_pose(o.camera);
        if (!request.camera) return fail_with(kCmd, render::camera_pose_error("--camera", o.camera));
    }
    return report(kCmd, o.input, exports::export_godot(file->effect, request));
}

int run_godot4(const ExportOptions& o) {
    constexpr const char* kCmd = "export godot4";
    auto file = load_for_render(kCmd, o.input);
    if (!file) return 1;
    return report(kCmd, o.input, exports::export_godot4(file->effect, scene_request(o)));
}

int run_webgl(const ExportOptions& o) {
    constexpr const char* kCmd = "export webgl";
    auto file = load_for_render(kCmd, o.input);
    if (!file) return 1;
    try {
        const std::string title = std::filesystem::path(o.input).stem().string();
        for (const std::string& f : web::write_standalone(file->effect, title, o.out, o.seed))
            std::printf("wrote %s\n", f.c_str());
    } catch (const std::invalid_argument& e) {  // web::PageError, shader::GenerateError
        return fail_with(kCmd, o.input + ": " + e.what());
    }
    return 0;
}

int run(shader::Backend backend, const ExportOptions& o) {
    if (backend == shader::Backend::WebGl) return run_webgl(o);
    if (backend == shader::Backend::Godot) return run_godot(o);
    if (backend == shader::Backend::Godot4) return run_godot4(o);
    return run_single(backend, o);
}

}  // namespace

void register_export(CLI::App& app) {
    auto* group = app.add_subcommand("export", "Export an effect to a game engine or the GPU as generated shader code");
    group->require_subcommand(1);
    for (int b = 0; b < shader::kBackendCount; ++b) {
        const auto backend = static_cast<shader::Backend>(b);
        auto o = std::make_shared<ExportOptions>();
        const bool godot = backend == shader::Backend::Godot;
        const bool folder = godot || backend == shader::Backend::Godot4 || backend == shader::Backend::WebGl;
        static const char* const kHelp[] = {
            "GLSL 4.3 compute shader stepping particle records in buffers (OUT: a .comp file)",
            "Godot 3 scene: a Particles node with the generated shaders (OUT: a folder, made if missing)",
            "Godot 4 scene: a GPUParticles3D with the generated .gdshader files (OUT: a folder, made if missing)",
            "HLSL for Unity VFX Graph Custom HLSL blocks (OUT: a .hlsl file)",
            "HLSL for Unreal Niagara Custom HLSL nodes (OUT: a .hlsl file)",
            "Standalone web page with the live WebGL 2 preview (OUT: a folder, made if missing: index.html and its assets)"};
        auto* cmd = group->add_subcommand(std::string(shader::backend_name(backend)), kHelp[b]);
        cmd->add_option("file", o->input, "Effect file (.neatfx)")->required();
        cmd->add_option("-o,--output", o->out, folder ? "Output folder" : "Output file")->required();
        cmd->add_option("--seed", o->seed, "Seed of the particles' random draws")->capture_default_str();
        if (godot) {
            cmd->add_option("--size", o->size, "Preview window WxH, pixels")->capture_default_str();
            cmd->add_option("--camera", o->camera, "Preview camera yaw,pitch,dist (default: auto-framed as neatfx render)");
        }
        cmd->callback([o, backend] { throw CLI::RuntimeError(run(backend, *o)); });
    }
}

}  // namespace neatfx::cli
