// The zoom view's network drawing as a pure layout (paper Fig. 4b): inputs (and the bias) on the
// top row, outputs on the bottom row, hidden nodes in between by depth, ordered to cross less. No GL, no ImGui: the
// zoom view scales these unit-square positions into its panel and draws them with ImGui draw
// lists; tests check the layout directly.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fx/layout.h"
#include "neat/genome.h"

namespace neatfx::app {

/// One node of the drawing.
struct GraphNode {
    neat::NodeId id = 0;
    neat::NodeKind kind = neat::NodeKind::Hidden;
    std::string label;  ///< "Px", "Dc", "bias", "Vx", "R", ...; hidden nodes "h<id>"
    int depth = 0;      ///< 0 for inputs and bias; 1 + deepest source for hidden; outputs: rows-1
    float x = 0.5f;     ///< 0..1, left to right
    float y = 0.0f;     ///< 0 top row (inputs) .. 1 bottom row (outputs)
};

/// One connection gene, by node index into GraphLayout::nodes.
struct GraphEdge {
    int from = 0, to = 0;
    double weight = 0.0;
    bool enabled = true;
    neat::Innovation innovation = 0;
};

struct GraphLayout {
    std::vector<GraphNode> nodes;  ///< inputs, bias, outputs in genome order, then hidden by depth
    std::vector<GraphEdge> edges;  ///< genome order; edges to unknown nodes are left out
    int rows = 2;                  ///< distinct y rows: inputs, each hidden depth, outputs
    double max_abs_weight = 0.0;   ///< over enabled edges (for thickness scaling)
};

/// Lays `genome` out. Input labels come from `layout.inputs` (genome input order), output labels
/// from `layout.outputs`; missing names fall back to "in<k>" / "out<k>". Hidden depth is the
/// longest path over enabled and disabled connections from an input (a cycle, which
/// feed-forward genomes never have, is cut). Nodes of one row are spread evenly; inputs and
/// outputs in port order, hidden rows in the order of fewest weighted crossings that barycentre
/// sweeps found (Sugiyama), starting from node id order; deterministic, so the drawing is stable.
/// `order_rows` false keeps hidden rows in node id order (the baseline the ordering is measured
/// against).
GraphLayout layout_network(const neat::Genome& genome, const fx::NetworkLayout& layout, bool order_rows = true);

/// Pairs of drawn edges that cross (not at a shared node): enabled ones (and disabled ones when
/// `include_disabled`) with |weight| >= min_abs_weight.
int count_crossings(const GraphLayout& g, double min_abs_weight = 0.0, bool include_disabled = false);
/// The crossings of enabled edges, each weighted by the weaker |weight| of the pair (what the
/// ordering minimises: two strong links crossing are what a reader notices).
double weighted_crossings(const GraphLayout& g);

/// The edge whose segment passes nearest to point (px, py), within `radius`; -1 if none. Node
/// positions are taken as (x * width, y * height), the same space as px, py and radius (pixels
/// in the zoom view). Disabled edges count only when `include_disabled`, and edges weaker than
/// `min_abs_weight` (hidden) never.
int edge_near(const GraphLayout& g, float px, float py, float radius, float width, float height,
              bool include_disabled, double min_abs_weight = 0.0);

/// How much each node drives node `target`: the sum over enabled paths to it of the product of
/// |weight| (1 for `target` itself), per node index; 0 for nodes that do not reach it.
std::vector<double> drive_of(const GraphLayout& g, int target);
/// The edges on enabled paths into `target` (what the zoom view highlights), per edge index.
std::vector<bool> edges_driving(const GraphLayout& g, int target);
/// One line for output node `target` in words ("Red depends mostly on distance from centre"),
/// names given by `words` (a node's label to designer words).
std::string output_summary(const GraphLayout& g, int target, std::string (*words)(std::string_view));

}  // namespace neatfx::app
