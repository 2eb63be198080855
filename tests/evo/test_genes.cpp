// The settings genes (evo/genes.h): drawn per candidate from the schema's reset ranges, mutated
// rarely, and a genome refitted when the ports change.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "evo/genes.h"
#include "fx/layout.h"
#include "fx/settings.h"
#include "neat/markings.h"

namespace neatfx::evo {
namespace {

TEST(Genes, ADrawStaysInTheSchemasResetRangesAndLeavesFixedFieldsAlone) {
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        Rng rng(40 + static_cast<uint64_t>(c));
        for (int k = 0; k < 50; ++k) {
            fx::EffectSettings s = fx::default_settings(cls);
            const fx::EffectSettings before = s;
            draw_genes(s, cls, false, rng);
            EXPECT_EQ(fx::validate_settings(s), "");
            for (const fx::SettingField& f : fx::settings_schema()) {
                if (f.type == fx::FieldType::Text || f.type == fx::FieldType::Choice || f.type == fx::FieldType::Flag)
                    continue;
                const double v = fx::field_value(s, f);
                if (!is_gene(f)) {
                    EXPECT_EQ(v, fx::field_value(before, f)) << f.key << " is designer-fixed";
                } else if (f.key == "emission_rate" && s.burst_count > 0) {
                    EXPECT_EQ(v, 0.0) << "bursts instead of a stream";
                } else if ((f.key == "burst_count" || f.key == "burst_interval") && s.burst_count == 0) {
                    EXPECT_EQ(v, 0.0) << "a stream has no bursts";
                } else if (f.key == "burst_count") {  // drawn as a share of the particle budget
                    EXPECT_GE(v, std::floor(f.gene.reset_lo * s.max_particles) - 1e-6);
                    EXPECT_LE(v, f.gene.reset_hi * s.max_particles + 1e-6);
                } else if (f.gene.reset_hi > f.gene.reset_lo && v != fx::field_value(before, f)) {
                    EXPECT_GE(v, f.gene.reset_lo - 1e-6) << f.key;
                    EXPECT_LE(v, f.gene.reset_hi + 1e-6) << f.key;
                }
            }
        }
    }
}

TEST(Genes, ResetsDrawDifferentShapesSizesAndInputSets) {
    Rng rng(5);
    std::set<int> shapes;
    std::set<float> sizes;
    std::set<std::vector<std::string>> inputs;
    for (int k = 0; k < 40; ++k) {
        fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
        draw_genes(s, fx::EffectClass::Generic, false, rng);
        shapes.insert(static_cast<int>(s.shape));
        sizes.insert(s.particle_size);
        inputs.insert(fx::network_layout(fx::EffectClass::Generic, s).input_names());
    }
    EXPECT_GE(shapes.size(), 4u);
    EXPECT_GE(sizes.size(), 30u);
    EXPECT_GE(inputs.size(), 4u);
}

TEST(Genes, PaperLayoutsKeepThePapersPorts) {
    Rng rng(6);
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        const fx::EffectSettings d = fx::default_settings(cls);
        for (int k = 0; k < 20; ++k) {
            fx::EffectSettings s = d;
            draw_genes(s, cls, /*paper_layouts=*/true, rng);
            for (int m = 0; m < 10; ++m) mutate_genes(s, cls, 3.0, true, rng);
            EXPECT_EQ(fx::network_layout(cls, s).input_names(), fx::network_layout(cls, d).input_names());
            EXPECT_EQ(fx::network_layout(cls, s).output_names(), fx::network_layout(cls, d).output_names());
        }
    }
}

TEST(Genes, MutationChangesFewGenesAtStrengthOneAndNoneAtZero) {
    Rng rng(7);
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Trail);
    draw_genes(s, fx::EffectClass::Trail, false, rng);
    const fx::EffectSettings parent = s;
    EXPECT_FALSE(mutate_genes(s, fx::EffectClass::Trail, 0.0, false, rng));
    EXPECT_EQ(s, parent);
    int changed = 0, genes = 0;
    for (int k = 0; k < 100; ++k) {
        fx::EffectSettings c = parent;
        mutate_genes(c, fx::EffectClass::Trail, 1.0, false, rng);
        EXPECT_EQ(fx::validate_settings(c), "");
        for (const fx::SettingField& f : fx::settings_schema()) {
            if (!is_gene(f) || f.type == fx::FieldType::Text) continue;
            ++genes;
            changed += fx::field_value(c, f) != fx::field_value(parent, f);
        }
    }
    EXPECT_GT(changed, 0);
    EXPECT_LT(changed * 5, genes);  // under a fifth of the genes per mutation
}

neat::Genome minimal_for(fx::EffectClass cls, const fx::EffectSettings& s, uint64_t seed) {
    Rng rng(seed);
    return neat::minimal_genome(fx::network_layout(cls, s).minimal(), neat::Activation::Sine,
                                neat::Activation::Tanh, 1.0, rng);
}

TEST(Genes, FitToLayoutConnectsANewInputAndKeepsHiddenNodes) {
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    neat::Genome g = minimal_for(fx::EffectClass::Generic, s, 1);
    const neat::Innovation split = g.connections.front().innovation;
    const neat::NodeId h = neat::split_node_id(split, 0);
    const auto& old = g.connections.front();
    g.add_node({h, neat::NodeKind::Hidden, neat::Activation::Sine});
    g.add_connection({neat::connection_innovation(old.in, h), old.in, h, 1.0, true});
    g.add_connection({neat::connection_innovation(h, old.out), h, old.out, 0.5, true});
    s.input_age = true;
    const fx::NetworkLayout layout = fx::network_layout(fx::EffectClass::Generic, s);
    Rng rng(2);
    const neat::Genome fit = fit_to_layout(g, layout, 1.0, rng);
    EXPECT_EQ(fx::check_layout(fit, layout), "");
    EXPECT_GE(fit.node_index(h), 0);
    const neat::NodeId age = neat::io_node_id(neat::NodeKind::Input, "Age");
    int from_age = 0;
    for (const auto& c : fit.connections) from_age += c.in == age;
    EXPECT_EQ(from_age, static_cast<int>(layout.outputs.size()));
    EXPECT_EQ(fit.connections.size(), g.connections.size() + layout.outputs.size());
}

TEST(Genes, FitToLayoutHandsAGoneOutputsEdgesToTheNewOne) {
    // Cartesian Vx Vy Vz -> cylinder Vr Va Vt: the network behind each velocity output is kept.
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    const neat::Genome g = minimal_for(fx::EffectClass::Generic, s, 3);
    s.velocity_frame = fx::VelocityFrame::Cylinder;
    const fx::NetworkLayout layout = fx::network_layout(fx::EffectClass::Generic, s);
    Rng rng(4);
    const neat::Genome fit = fit_to_layout(g, layout, 1.0, rng);
    EXPECT_EQ(fx::check_layout(fit, layout), "");
    ASSERT_EQ(fit.connections.size(), g.connections.size());
    const neat::NodeId vx = neat::io_node_id(neat::NodeKind::Output, "Vx");
    const neat::NodeId vr = neat::io_node_id(neat::NodeKind::Output, "Vr");
    for (const auto& c : g.connections) {
        if (c.out != vx) continue;
        const int i = fit.connection_index(neat::connection_innovation(c.in, vr));
        ASSERT_GE(i, 0);
        EXPECT_EQ(fit.connections[static_cast<size_t>(i)].weight, c.weight);
    }
}

}  // namespace
}  // namespace neatfx::evo
