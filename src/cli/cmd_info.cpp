// `neatfx info FILE`: a summary of an effect file: class, activation, network, every setting the
// class uses (labels, values and units from the schema table), lineage, metadata.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "fx/settings_schema.h"
#include "io/effect_file.h"
#include "neat/activation.h"

namespace neatfx::cli {

namespace {

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
}

std::string value_text(const fx::EffectSettings& s, const fx::SettingField& f) {
    char buf[64];
    switch (f.type) {
        case fx::FieldType::Count: return std::to_string(s.*f.count);
        case fx::FieldType::Number: std::snprintf(buf, sizeof buf, "%g", fx::field_value(s, f)); break;
        case fx::FieldType::Flag: return s.*f.flag ? "on" : "off";
        case fx::FieldType::Choice: return std::string(f.choices[static_cast<size_t>(f.get_choice(s))]);
        case fx::FieldType::Text: return (s.*f.text).empty() ? "(built-in)" : s.*f.text;
    }
    return f.unit.empty() ? buf : std::string(buf) + " " + std::string(f.unit);
}

int run_info(const std::string& path) {
    evo::EffectAsset f;
    try {
        f = io::load_effect(path);
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx info: %s\n", e.what());
        return 1;
    }
    const fx::Effect& e = f.effect.get();
    const auto& g = e.genome;
    const fx::NetworkLayout layout = fx::effect_layout(e);
    std::printf("file:        %s\n", path.c_str());
    std::printf("class:       %s\n", std::string(fx::class_name(e.cls)).c_str());
    std::printf("activation:  hidden %s, output %s%s\n",
                std::string(neat::activation_name(g.hidden_activation)).c_str(),
                std::string(neat::activation_name(g.output_activation)).c_str(),
                g.per_node_activation ? " (per-node activations on)" : "");
    std::printf("network:     %s -> %s\n", joined(layout.input_names()).c_str(),
                joined(layout.output_names()).c_str());
    std::printf("nodes:       %zu (%d hidden)\n", g.nodes.size(), g.num_hidden());
    std::printf("connections: %d enabled of %zu\n", g.num_enabled_connections(), g.connections.size());
    int group = -1;
    for (const fx::SettingField& field : fx::settings_schema()) {
        if (!field.applies_to(e.cls)) continue;
        if (static_cast<int>(field.group) != group) {
            group = static_cast<int>(field.group);
            std::printf("%s:\n", std::string(fx::group_name(field.group)).c_str());
        }
        std::printf("  %-26s %s\n", (std::string(field.label) + ":").c_str(),
                    value_text(e.settings, field).c_str());
    }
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
