// `neatfx info FILE`: a summary of an effect file (class, activation, network, settings,
// lineage, metadata).
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "io/effect_file.h"
#include "neat/activation.h"

namespace neatfx::cli {

namespace {

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
}

int run_info(const std::string& path) {
    io::EffectFile f;
    try {
        f = io::load_effect(path);
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx info: %s\n", e.what());
        return 1;
    }
    const auto& e = f.effect;
    const auto& s = e.settings;
    const auto& g = e.genome;
    const fx::NetworkLayout layout = fx::effect_layout(e);
    std::printf("file:        %s\n", path.c_str());
    std::printf("class:       %s\n", std::string(fx::class_name(e.cls)).c_str());
    std::printf("activation:  hidden %s, output %s%s\n",
                std::string(neat::activation_name(g.hidden_activation)).c_str(),
                std::string(neat::activation_name(g.output_activation)).c_str(),
                g.per_node_activation ? " (per-node activations on)" : "");
    std::printf("network:     %s -> %s\n", joined(layout.inputs).c_str(), joined(layout.outputs).c_str());
    std::printf("nodes:       %zu (%d hidden)\n", g.nodes.size(), g.num_hidden());
    std::printf("connections: %d enabled of %zu\n", g.num_enabled_connections(), g.connections.size());
    std::printf("emission:    %u max particles, %g/s, burst %u every %g s, ttl %g..%g s\n",
                s.max_particles, s.emission_rate, s.burst_count, s.burst_interval, s.ttl_min, s.ttl_max);
    std::printf("shape:       %s %g x %g x %g\n", std::string(fx::shape_name(s.shape)).c_str(),
                s.shape_size.x, s.shape_size.y, s.shape_size.z);
    std::printf("motion:      speed scale %g, max speed %g units/s\n", s.speed_scale, s.max_speed);
    std::printf("look:        size %g, %s blend, texture %s\n", s.particle_size,
                std::string(fx::blend_name(s.blend)).c_str(),
                s.texture.empty() ? "(built-in disc)" : s.texture.c_str());
    if (e.cls == fx::EffectClass::Beam)
        std::printf("beam:        target (%g, %g, %g), %u beams, %u control points%s\n",
                    s.beam_target.x, s.beam_target.y, s.beam_target.z, s.beams_per_system,
                    s.control_points, s.beam_pin_ends ? ", ends pinned" : "");
    if (e.cls == fx::EffectClass::Plane)
        std::printf("plane:       quad size %g, rise speed %g units/s\n", s.quad_size, s.rise_speed);
    if (e.cls == fx::EffectClass::Trail)
        std::printf("trail:       %u points every %g s, size %g\n", s.trail_length,
                    s.trail_interval, s.trail_size);
    std::printf("lineage:     id %s, generation %llu, parents %s\n",
                f.lineage.id.empty() ? "(none)" : f.lineage.id.c_str(),
                static_cast<unsigned long long>(f.lineage.generation),
                f.lineage.parents.empty() ? "(none)" : joined(f.lineage.parents).c_str());
    if (!f.metadata.name.empty()) std::printf("name:        %s\n", f.metadata.name.c_str());
    if (!f.metadata.author.empty()) std::printf("author:      %s\n", f.metadata.author.c_str());
    if (!f.metadata.notes.empty()) std::printf("notes:       %s\n", f.metadata.notes.c_str());
    return 0;
}

}  // namespace

void register_info(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    auto* cmd = app.add_subcommand("info", "Print a summary of an effect file");
    cmd->add_option("file", *path, "Effect file (.neatfx)")->required();
    cmd->callback([path] { throw CLI::RuntimeError(run_info(*path)); });
}

}  // namespace neatfx::cli
