// The effect each simulation benchmark runs, shared by `neatfx bench sim` (cli/cmd_bench_sim.cpp)
// and bench/bench_sim.cpp. Header-only benchmark support, outside the game runtime.
#pragma once

#include <algorithm>
#include <cstddef>

#include <utility>
#include <vector>

#include "fx/effect.h"
#include "fx/effect_class.h"
#include "neat/genome.h"
#include "neat/markings.h"

namespace neatfx::research {

/// The bench genome (bench/genomes: the generic layout, Px Py Pz Dc + bias -> Vx Vy Vz R G B)
/// fitted to class `cls`: generic, trail and beam use it as it is (beam reads Dt where generic
/// reads Dc); a planar class (plane) drops the Py input and the Vy output with their connections. Its input, bias
/// and output nodes are renamed to the class layout's ids (neat/markings.h) in column order.
inline neat::Genome fit_bench_genome(neat::Genome g, fx::EffectClass cls) {
    auto nth = [&](neat::NodeKind kind, int n) {
        for (const auto& node : g.nodes)
            if (node.kind == kind && n-- == 0) return node.id;
        return neat::NodeId(~0ull);
    };
    if (fx::class_info(cls).planar) {
        const neat::NodeId py = nth(neat::NodeKind::Input, 1), vy = nth(neat::NodeKind::Output, 1);
        std::erase_if(g.nodes, [&](const neat::NodeGene& n) { return n.id == py || n.id == vy; });
        std::erase_if(g.connections, [&](const neat::ConnectionGene& c) {
            return c.in == py || c.out == py || c.in == vy || c.out == vy;
        });
    }
    const neat::MinimalLayout layout = fx::network_layout(cls, fx::default_settings(cls)).minimal();
    std::vector<std::pair<neat::NodeId, neat::NodeId>> rename;
    size_t in_k = 0, out_k = 0;
    for (auto& n : g.nodes) {
        neat::NodeId to = n.id;
        if (n.kind == neat::NodeKind::Input && in_k < layout.inputs.size()) to = layout.inputs[in_k++];
        if (n.kind == neat::NodeKind::Output && out_k < layout.outputs.size()) to = layout.outputs[out_k++];
        if (n.kind == neat::NodeKind::Bias) to = neat::io_node_id(neat::NodeKind::Bias, "bias");
        rename.push_back({n.id, to});
        n.id = to;
    }
    auto renamed = [&](neat::NodeId id) {
        for (const auto& [from, to] : rename)
            if (from == id) return to;
        return id;
    };
    for (auto& c : g.connections) {
        c.in = renamed(c.in);
        c.out = renamed(c.out);
    }
    neat::remark_connections(g);
    return g;
}

/// An effect of class `cls` with genome `g` (fitted) that holds `elements` network lanes at
/// steady state: max = `elements` owners (plane /4 quads, beam /8 beams of 8 points), lives of
/// 8-12 s, an emission rate (per s) 2% above the replacement rate so the cap holds.
inline fx::CheckedEffect bench_effect(fx::EffectClass cls, const neat::Genome& g, size_t elements) {
    fx::Effect e;
    e.cls = cls;
    e.settings = fx::default_settings(cls);
    fx::EffectSettings& s = e.settings;
    s.shape = fx::Shape::Sphere;
    s.shape_size = {1.0f, 1.0f, 1.0f};
    s.ttl_min = 8.0f;
    s.ttl_max = 12.0f;
    s.control_points = 8;  // beams of 8 points (the other classes ignore it)
    const size_t owners = elements / fx::elements_per_owner(cls, s);
    fx::set_fixed_owners(cls, s, static_cast<uint32_t>(std::max<size_t>(owners, 1)));
    s.max_particles = static_cast<uint32_t>(std::max<size_t>(owners, 1));
    s.emission_rate = static_cast<float>(1.02 * static_cast<double>(owners) / 10.0);
    s.trail_length = 8;
    e.genome = fit_bench_genome(g, cls);
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

}  // namespace neatfx::research
