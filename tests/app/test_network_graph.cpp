/// The zoom view's network layout (app/network_graph.h): inputs on the top row, outputs on the
/// bottom row, hidden nodes between by depth; labels from the class layout; weights kept.
#include <algorithm>
#include <cctype>

#include <gtest/gtest.h>

#include "app/network_graph.h"
#include "app/words.h"
#include "fx/effect.h"
#include "fx/layout.h"
#include "neat/mutation.h"

namespace neatfx::app {
namespace {

const GraphNode* find(const GraphLayout& g, const std::string& label) {
    for (const auto& n : g.nodes) {
        if (n.label == label) return &n;
    }
    return nullptr;
}

TEST(NetworkGraph, MinimalGenericGenomeHasTwoRowsWithThePaperLabels) {
    Rng rng(3);
    const fx::Effect e = fx::random_effect(fx::EffectClass::Generic, rng).get();
    const GraphLayout g = layout_network(e.genome, fx::effect_layout(e));
    EXPECT_EQ(g.rows, 2);
    for (const char* in : {"Px", "Py", "Pz", "Dc", "bias"}) {
        const GraphNode* n = find(g, in);
        ASSERT_NE(n, nullptr) << in;
        EXPECT_FLOAT_EQ(n->y, 0.0f) << in;
    }
    for (const char* out : {"Vx", "Vy", "Vz", "R", "G", "B"}) {
        const GraphNode* n = find(g, out);
        ASSERT_NE(n, nullptr) << out;
        EXPECT_FLOAT_EQ(n->y, 1.0f) << out;
    }
    EXPECT_EQ(g.edges.size(), e.genome.connections.size());
    // Inputs left to right in genome order, all inside (0, 1).
    EXPECT_LT(find(g, "Px")->x, find(g, "Py")->x);
    EXPECT_LT(find(g, "Dc")->x, find(g, "bias")->x);
    for (const auto& n : g.nodes) {
        EXPECT_GT(n.x, 0.0f);
        EXPECT_LT(n.x, 1.0f);
    }
    EXPECT_GT(g.max_abs_weight, 0.0);
}

TEST(NetworkGraph, HiddenNodesSitBetweenByDepth) {
    Rng rng(5);
    fx::Effect e = fx::random_effect(fx::EffectClass::Beam, rng).edit();
    const auto layout = fx::effect_layout(e);
    // Split one connection, then split the new node's outgoing connection: a chain of two.
    ASSERT_TRUE(neat::mutate_add_node(e.genome, rng));
    const neat::NodeId first = e.genome.nodes.back().id;
    const auto out_of_first = std::find_if(e.genome.connections.begin(), e.genome.connections.end(),
                                           [&](const neat::ConnectionGene& c) { return c.in == first && c.enabled; });
    ASSERT_NE(out_of_first, e.genome.connections.end());
    // Disable every other enabled connection so the next split must be first -> out.
    for (auto& c : e.genome.connections) c.enabled = c.in == first && c.out == out_of_first->out;
    ASSERT_TRUE(neat::mutate_add_node(e.genome, rng));
    const GraphLayout g = layout_network(e.genome, layout);
    EXPECT_EQ(g.rows, 4);  // inputs, depth 1, depth 2, outputs
    const GraphNode *h1 = nullptr, *h2 = nullptr;
    for (const auto& n : g.nodes) {
        if (n.kind == neat::NodeKind::Hidden) (n.id == first ? h1 : h2) = &n;
    }
    ASSERT_NE(h1, nullptr);
    EXPECT_EQ(h1->label.substr(0, 1), "h");  // hidden nodes are numbered h1, h2, ...
    ASSERT_NE(h2, nullptr);
    EXPECT_GT(h1->y, 0.0f);
    EXPECT_LT(h1->y, h2->y);
    EXPECT_LT(h2->y, 1.0f);
    ASSERT_NE(find(g, "Dt"), nullptr);  // the beam's input
    // Disabled genes are kept (drawn faint), flagged.
    EXPECT_TRUE(std::any_of(g.edges.begin(), g.edges.end(), [](const GraphEdge& x) { return !x.enabled; }));
}

TEST(NetworkGraph, EdgeNearFindsTheSegmentUnderThePointer) {
    Rng rng(9);
    const fx::Effect e = fx::random_effect(fx::EffectClass::Plane, rng).get();
    const GraphLayout g = layout_network(e.genome, fx::effect_layout(e));
    ASSERT_FALSE(g.edges.empty());
    const GraphEdge& target = g.edges.front();
    const auto& a = g.nodes[static_cast<size_t>(target.from)];
    const auto& b = g.nodes[static_cast<size_t>(target.to)];
    // A point a tenth of the way along the edge (near its source, where fewer edges cross).
    const float px = (a.x + 0.1f * (b.x - a.x)) * 400.0f, py = (a.y + 0.1f * (b.y - a.y)) * 300.0f;
    const int hit = edge_near(g, px, py, 4.0f, 400.0f, 300.0f, true);
    ASSERT_GE(hit, 0);
    const GraphEdge& h = g.edges[static_cast<size_t>(hit)];
    EXPECT_EQ(h.from, target.from);  // the nearest edge leaves the same node at that point
    EXPECT_EQ(edge_near(g, -100.0f, -100.0f, 4.0f, 400.0f, 300.0f, true), -1);
}

TEST(NetworkGraph, WhatDrivesAnOutputInWords) {
    // Px and Dc on top, a hidden node between, Red and Green at the bottom.
    GraphLayout g;
    auto node = [&](neat::NodeKind k, const char* label, float y) {
        GraphNode n;
        n.kind = k;
        n.label = label;
        n.y = y;
        g.nodes.push_back(n);
        return static_cast<int>(g.nodes.size() - 1);
    };
    const int px = node(neat::NodeKind::Input, "Px", 0), dc = node(neat::NodeKind::Input, "Dc", 0);
    const int bias = node(neat::NodeKind::Bias, "bias", 0), h = node(neat::NodeKind::Hidden, "h1", 0.5f);
    const int red = node(neat::NodeKind::Output, "R", 1), green = node(neat::NodeKind::Output, "G", 1);
    g.edges = {{px, red, 0.2, true, 1}, {dc, h, 2.0, true, 2}, {h, red, -1.5, true, 3},
               {bias, red, 3.0, true, 4}, {px, h, 5.0, false, 5}};
    const std::vector<double> d = drive_of(g, red);
    EXPECT_DOUBLE_EQ(d[static_cast<size_t>(dc)], 3.0);   // |2| x |-1.5| through the hidden node
    EXPECT_DOUBLE_EQ(d[static_cast<size_t>(px)], 0.2);   // the disabled link does not count
    EXPECT_DOUBLE_EQ(d[static_cast<size_t>(green)], 0.0);
    EXPECT_EQ(edges_driving(g, red), (std::vector<bool>{true, true, true, true, false}));
    EXPECT_EQ(output_summary(g, red, &port_words),
              port_words("R") + " depends mostly on " + [] {
                  std::string w = port_words("Dc");
                  w[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(w[0])));
                  return w;
              }());
    EXPECT_EQ(output_summary(g, green, &port_words), port_words("G") + " is the same for every particle");
    g.edges[0].weight = 2.5;  // Px now nearly as strong: both are named
    EXPECT_NE(output_summary(g, red, &port_words).find(" and "), std::string::npos);
}

}  // namespace
}  // namespace neatfx::app
