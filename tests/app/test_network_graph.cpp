/// The zoom view's network layout (app/network_graph.h): inputs on the top row, outputs on the
/// bottom row, hidden nodes between by depth; labels from the class layout; weights kept.
#include <algorithm>
#include <cctype>
#include <cstdio>

#include <gtest/gtest.h>

#include "app/network_graph.h"
#include "app/words.h"
#include "fx/effect.h"
#include "fx/layout.h"
#include "neat/mutation.h"
#include "tests/fx/minimal_effect.h"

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
    const fx::Effect e = neatfx::fixtures::minimal_effect(fx::EffectClass::Generic, rng).get();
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
    fx::Effect e = neatfx::fixtures::minimal_effect(fx::EffectClass::Beam, rng).edit();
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
    const fx::Effect e = neatfx::fixtures::minimal_effect(fx::EffectClass::Plane, rng).get();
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

// The barycentre ordering of hidden rows never draws more weighted crossings than node id order,
// and on grown networks (40 add-node and add-connection mutations) it draws clearly fewer.
TEST(NetworkGraph, OrderedHiddenRowsCrossLessThanNodeIdOrder) {
    double ordered = 0, by_id = 0;
    int crossings_ordered = 0, crossings_by_id = 0;
    for (uint64_t seed = 1; seed <= 12; ++seed) {
        Rng rng(seed);
        fx::Effect e = neatfx::fixtures::minimal_effect(static_cast<fx::EffectClass>(seed % 4), rng).edit();
        neat::MutationSettings m;
        m.feed_forward = true;
        for (int k = 0; k < 40; ++k) {
            neat::mutate_add_node(e.genome, rng);
            neat::mutate_add_connection(e.genome, m, rng);
            neat::mutate_weights(e.genome, m, rng);
        }
        const auto layout = fx::effect_layout(e);
        const GraphLayout a = layout_network(e.genome, layout), b = layout_network(e.genome, layout, false);
        EXPECT_LE(weighted_crossings(a), weighted_crossings(b) + 1e-9) << seed;
        ordered += weighted_crossings(a);
        by_id += weighted_crossings(b);
        crossings_ordered += count_crossings(a);
        crossings_by_id += count_crossings(b);
        // Same nodes in the same rows: only the order within hidden rows moved.
        ASSERT_EQ(a.nodes.size(), b.nodes.size());
        for (size_t i = 0; i < a.nodes.size(); ++i) {
            EXPECT_EQ(a.nodes[i].depth, b.nodes[i].depth);
            if (a.nodes[i].kind != neat::NodeKind::Hidden) EXPECT_EQ(a.nodes[i].x, b.nodes[i].x);
        }
    }
    std::printf("weighted crossings: %.1f by node id, %.1f ordered; crossings %d and %d\n", by_id, ordered,
                crossings_by_id, crossings_ordered);
    EXPECT_LT(ordered, 0.9 * by_id);
}

TEST(NetworkGraph, CrossingsCountOnlyShownEdgesThatMeetInside) {
    GraphLayout g;
    g.rows = 2;
    const auto node = [](float x, float y) {
        GraphNode n;
        n.x = x;
        n.y = y;
        return n;
    };
    g.nodes = {node(0.2f, 0), node(0.8f, 0), node(0.2f, 1), node(0.8f, 1)};
    g.edges = {{0, 3, 1.0, true, 1}, {1, 2, 0.1, true, 2}};  // an X
    EXPECT_EQ(count_crossings(g), 1);
    EXPECT_EQ(count_crossings(g, 0.5), 0);  // the weak one hidden
    EXPECT_DOUBLE_EQ(weighted_crossings(g), 0.1);
    g.edges[1].enabled = false;
    EXPECT_EQ(count_crossings(g), 0);
    EXPECT_EQ(count_crossings(g, 0.0, true), 1);
    g.edges = {{0, 3, 1.0, true, 1}, {0, 2, 1.0, true, 2}};  // a shared end is no crossing
    EXPECT_EQ(count_crossings(g), 0);
}

}  // namespace
}  // namespace neatfx::app
