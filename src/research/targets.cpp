// The benchmark targets (research/targets.h): hand-wired networks. Outputs are Identity, so fx
// applies tanh: velocity = top speed x tanh(sum), colour = (tanh(sum) + 1) / 2.
#include "research/targets.h"

#include <map>
#include <stdexcept>

#include "neat/markings.h"

namespace neatfx::research {

namespace {

/// An effect wired by hand: connections between named ports ("Px", "bias", "Vx") and hidden
/// nodes ("h0", "h1": created on first use, with the genome's hidden activation).
struct Wiring {
    fx::Effect e;
    std::string name;
    std::map<std::string, neat::NodeId> hidden;

    Wiring(fx::EffectClass cls, fx::EffectSettings s, neat::Activation act, std::string n) : name(std::move(n)) {
        e.cls = cls;
        e.settings = s;
        Rng unused(0);
        e.genome = neat::minimal_genome(fx::effect_layout(e).minimal(), act, neat::Activation::Identity, 0.0, unused);
        e.genome.connections.clear();
    }
    neat::NodeId node(const std::string& port) {
        if (port == "bias") return neat::io_node_id(neat::NodeKind::Bias, "bias");
        if (port[0] == 'h') {
            auto [it, fresh] = hidden.try_emplace(port, neat::legacy_node_id(neat::text_hash("target:" + name), hidden.size()));
            if (fresh) e.genome.add_node({it->second, neat::NodeKind::Hidden, e.genome.hidden_activation});
            return it->second;
        }
        const fx::NetworkLayout l = fx::effect_layout(e);
        for (const auto& n : l.input_names())
            if (n == port) return neat::io_node_id(neat::NodeKind::Input, n);
        for (const auto& n : l.output_names())
            if (n == port) return neat::io_node_id(neat::NodeKind::Output, n);
        throw std::invalid_argument("target " + name + ": no port " + port);
    }
    Wiring& link(const std::string& from, const std::string& to, double w) {
        const neat::NodeId a = node(from), b = node(to);
        e.genome.add_connection({neat::connection_innovation(a, b), a, b, w, true});
        return *this;
    }
    Target done() {
        evo::EffectAsset asset;
        asset.effect = fx::CheckedEffect::check_or_throw(e);
        asset.metadata.name = name;
        asset.metadata.notes = "evolvability benchmark target (research/targets.cpp)";
        asset.lineage.id = "target-" + name;
        return {name, asset};
    }
};

fx::EffectSettings base(fx::EffectClass cls) { return fx::default_settings(cls); }

}  // namespace

std::vector<Target> build_targets() {
    using fx::EffectClass;
    using neat::Activation;
    std::vector<Target> t;
    {  // a campfire: rises and narrows, yellow at the base turning red as it climbs
        fx::EffectSettings s = base(EffectClass::Generic);
        s.shape = fx::Shape::Disk;
        s.shape_size = {0.5f, 0.5f, 0.5f};
        s.ttl_min = 1.0f;
        s.ttl_max = 1.8f;
        Wiring w(EffectClass::Generic, s, Activation::Tanh, "campfire");
        w.link("bias", "Vy", 1.2).link("Px", "Vx", -1.5).link("Pz", "Vz", -1.5);
        w.link("bias", "R", 2.0).link("bias", "G", 0.8).link("Py", "G", -1.2).link("bias", "B", -2.0);
        t.push_back(w.done());
    }
    {  // a magic vortex: a ring that spins around the vertical axis, violet
        fx::EffectSettings s = base(EffectClass::Generic);
        s.shape = fx::Shape::Ring;
        s.shape_size = {1.2f, 0.3f, 1.2f};
        Wiring w(EffectClass::Generic, s, Activation::Tanh, "vortex");
        w.link("Pz", "Vx", -2.0).link("Px", "Vz", 2.0).link("bias", "Vy", 0.25);
        w.link("bias", "R", 0.8).link("Dc", "R", -0.4).link("bias", "G", -1.5).link("bias", "B", 1.5);
        t.push_back(w.done());
    }
    {  // a burst: one explosion a second and a half, flying outward, orange
        fx::EffectSettings s = base(EffectClass::Generic);
        s.emission_rate = 0.0f;
        s.burst_count = 400;
        s.burst_interval = 1.5f;
        s.shape_size = {0.15f, 0.15f, 0.15f};
        s.ttl_min = 0.8f;
        s.ttl_max = 1.4f;
        Wiring w(EffectClass::Generic, s, Activation::Tanh, "burst");
        w.link("Px", "Vx", 4.0).link("Py", "Vy", 4.0).link("Pz", "Vz", 4.0);
        w.link("bias", "R", 2.0).link("bias", "G", 0.2).link("Dc", "G", -0.8).link("bias", "B", -1.5);
        t.push_back(w.done());
    }
    {  // a fountain: jets up and falls back over its life, water blue
        fx::EffectSettings s = base(EffectClass::Generic);
        s.input_age = true;
        s.shape = fx::Shape::Disk;
        s.shape_size = {0.15f, 0.15f, 0.15f};
        s.max_speed = 3.0f;
        Wiring w(EffectClass::Generic, s, Activation::Tanh, "fountain");
        w.link("bias", "Vy", 1.5).link("Age", "Vy", -3.5).link("Px", "Vx", 2.0).link("Pz", "Vz", 2.0);
        w.link("bias", "R", -1.5).link("bias", "G", 0.2).link("Py", "G", 0.6).link("bias", "B", 2.0);
        t.push_back(w.done());
    }
    {  // rain: small drops falling fast and slanted by wind, pale blue
        fx::EffectSettings s = base(EffectClass::Generic);
        s.shape = fx::Shape::Box;
        s.shape_size = {2.5f, 0.1f, 2.5f};
        s.particle_size = 0.15f;
        s.max_speed = 4.0f;
        Wiring w(EffectClass::Generic, s, Activation::Tanh, "rain");
        w.link("bias", "Vy", -2.0).link("bias", "Vx", 0.25);
        w.link("bias", "R", 0.0).link("bias", "G", 0.8).link("bias", "B", 2.0);
        t.push_back(w.done());
    }
    {  // a lightning beam: many bend points pushed sideways by fast sines, blue-white
        fx::EffectSettings s = base(EffectClass::Beam);
        s.control_points = 12;
        s.beam_pin_ends = true;
        Wiring w(EffectClass::Beam, s, Activation::Sine, "lightning");
        w.link("Px", "h0", 7.0).link("Py", "h0", 3.0).link("Px", "h1", 11.0).link("Pz", "h1", 2.0);
        w.link("h0", "Vy", 2.5).link("h1", "Vz", 2.5).link("h1", "Vy", -1.0);
        w.link("bias", "R", 0.4).link("bias", "G", 1.0).link("bias", "B", 2.0).link("h0", "R", 0.6);
        t.push_back(w.done());
    }
    {  // a rippling plane: quads pushed in waves by their distance from the centre
        fx::EffectSettings s = base(EffectClass::Plane);
        s.shape = fx::Shape::Disk;
        s.shape_size = {1.0f, 1.0f, 1.0f};
        Wiring w(EffectClass::Plane, s, Activation::Sine, "ripple");
        w.link("Dc", "h0", 6.0).link("Px", "h1", 4.0).link("Pz", "h1", 1.5);
        w.link("h0", "Vx", 1.5).link("h1", "Vz", 1.5).link("Px", "Vx", 0.4).link("Pz", "Vz", 0.4);
        w.link("h0", "R", 1.0).link("bias", "G", 0.5).link("h1", "B", 1.2).link("bias", "B", 0.8);
        t.push_back(w.done());
    }
    {  // a spiral trail: particles circle and climb, leaving helices, green to gold
        fx::EffectSettings s = base(EffectClass::Trail);
        s.shape = fx::Shape::Ring;
        s.shape_size = {0.8f, 0.3f, 0.8f};
        Wiring w(EffectClass::Trail, s, Activation::Tanh, "spiral");
        w.link("Pz", "Vx", -2.0).link("Px", "Vz", 2.0).link("bias", "Vy", 0.7);
        w.link("Py", "R", 1.2).link("bias", "G", 1.2).link("bias", "B", -1.0);
        t.push_back(w.done());
    }
    return t;
}

}  // namespace neatfx::research
