// Layered layout of a NEAT genome: longest-path depth, hidden rows ordered by barycentres
// (network_graph.h).
#include "app/network_graph.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace neatfx::app {

namespace {

/// Longest-path depth of every hidden node (inputs and bias 0); a cycle is cut by the
/// "visiting" mark, so any genome terminates.
void compute_depths(const neat::Genome& genome, const std::unordered_map<neat::NodeId, int>& index,
                    std::vector<int>& depth) {
    const size_t n = genome.nodes.size();
    std::vector<std::vector<int>> sources(n);
    for (const auto& c : genome.connections) {
        auto in = index.find(c.in), out = index.find(c.out);
        if (in == index.end() || out == index.end()) continue;
        sources[static_cast<size_t>(out->second)].push_back(in->second);
    }
    enum : char { kNew, kVisiting, kDone };
    std::vector<char> mark(n, kNew);
    depth.assign(n, 0);
    // Iterative DFS so that a deep chain of hidden nodes cannot overflow the stack.
    for (size_t root = 0; root < n; ++root) {
        if (mark[root] != kNew) continue;
        std::vector<std::pair<int, size_t>> stack{{static_cast<int>(root), 0}};
        mark[root] = kVisiting;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const auto& src = sources[static_cast<size_t>(node)];
            if (next < src.size()) {
                const int s = src[next++];
                if (mark[static_cast<size_t>(s)] == kNew) {
                    mark[static_cast<size_t>(s)] = kVisiting;
                    stack.push_back({s, 0});
                }
                continue;
            }
            const auto kind = genome.nodes[static_cast<size_t>(node)].kind;
            int d = 0;
            if (kind == neat::NodeKind::Hidden || kind == neat::NodeKind::Output) {
                for (int s : src) {
                    if (mark[static_cast<size_t>(s)] == kDone) d = std::max(d, depth[static_cast<size_t>(s)] + 1);
                }
            }
            depth[static_cast<size_t>(node)] = d;
            mark[static_cast<size_t>(node)] = kDone;
            stack.pop_back();
        }
    }
}

/// Spreads `count` nodes of one row over (0, 1): centres of equal slots.
float slot_x(int k, int count) { return (static_cast<float>(k) + 0.5f) / static_cast<float>(std::max(count, 1)); }

/// Sweeps of the barycentre heuristic (each one down the rows, then up).
constexpr int kOrderingSweeps = 4;

/// True when segments a-b and c-d cross at a point inside both (a shared end is no crossing).
bool segments_cross(const GraphNode& a, const GraphNode& b, const GraphNode& c, const GraphNode& d) {
    const auto orient = [](const GraphNode& p, const GraphNode& q, const GraphNode& r) {
        const double v = double(q.x - p.x) * double(r.y - p.y) - double(q.y - p.y) * double(r.x - p.x);
        return (v > 1e-12) - (v < -1e-12);
    };
    return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

/// Sugiyama's barycentre ordering of the hidden rows (inputs and outputs keep their port
/// order, which designers read): sweeps down and up move each hidden node to the |weight|-
/// weighted mean x of its neighbours in the rows already placed, then the row is respread in that
/// order. The ordering with the fewest weighted crossings is kept (the first one, by node id,
/// included), so it never draws more crossings than before.
void order_hidden_rows(GraphLayout& g) {
    std::vector<std::vector<int>> rows(static_cast<size_t>(g.rows));
    for (size_t i = 0; i < g.nodes.size(); ++i)
        if (g.nodes[i].kind == neat::NodeKind::Hidden) rows[static_cast<size_t>(g.nodes[i].depth)].push_back(static_cast<int>(i));
    const auto respread = [&](std::vector<int>& row, const std::vector<double>& key) {
        std::stable_sort(row.begin(), row.end(), [&](int a, int b) { return key[static_cast<size_t>(a)] < key[static_cast<size_t>(b)]; });
        for (size_t k = 0; k < row.size(); ++k)
            g.nodes[static_cast<size_t>(row[k])].x = slot_x(static_cast<int>(k), static_cast<int>(row.size()));
    };
    const auto sweep = [&](int row, bool from_above) {
        std::vector<double> key(g.nodes.size(), 0.0);
        for (int n : rows[static_cast<size_t>(row)]) {
            double sum = 0, weight = 0;
            for (const GraphEdge& e : g.edges) {
                const int other = e.to == n ? e.from : e.from == n ? e.to : -1;
                if (other < 0) continue;
                const int other_row = g.nodes[static_cast<size_t>(other)].depth;
                if (from_above ? other_row >= row : other_row <= row) continue;
                const double w = (e.enabled ? 1.0 : 0.1) * (std::isfinite(e.weight) ? std::abs(e.weight) : 0.0) + 1e-6;
                sum += w * g.nodes[static_cast<size_t>(other)].x;
                weight += w;
            }
            key[static_cast<size_t>(n)] = weight > 0 ? sum / weight : g.nodes[static_cast<size_t>(n)].x;
        }
        respread(rows[static_cast<size_t>(row)], key);
    };
    std::vector<float> best_x(g.nodes.size());
    for (size_t i = 0; i < g.nodes.size(); ++i) best_x[i] = g.nodes[i].x;
    double best = weighted_crossings(g);
    for (int s = 0; s < kOrderingSweeps && best > 0; ++s) {
        for (int r = 1; r < g.rows - 1; ++r) sweep(r, true);
        for (int r = g.rows - 2; r >= 1; --r) sweep(r, false);
        if (const double c = weighted_crossings(g); c < best) {
            best = c;
            for (size_t i = 0; i < g.nodes.size(); ++i) best_x[i] = g.nodes[i].x;
        }
    }
    for (size_t i = 0; i < g.nodes.size(); ++i) g.nodes[i].x = best_x[i];
}

}  // namespace

GraphLayout layout_network(const neat::Genome& genome, const fx::NetworkLayout& layout, bool order_rows) {
    GraphLayout g;
    std::unordered_map<neat::NodeId, int> index;
    for (size_t i = 0; i < genome.nodes.size(); ++i) index[genome.nodes[i].id] = static_cast<int>(i);
    std::vector<int> depth;
    compute_depths(genome, index, depth);

    // Rows: inputs + bias (0), hidden depths 1..H, outputs (H + 1).
    int max_hidden = 0;
    for (size_t i = 0; i < genome.nodes.size(); ++i) {
        if (genome.nodes[i].kind == neat::NodeKind::Hidden) max_hidden = std::max(max_hidden, std::max(depth[i], 1));
    }
    g.rows = max_hidden + 2;
    const int out_row = g.rows - 1;

    std::vector<int> top, bottom;
    std::vector<std::vector<int>> hidden(static_cast<size_t>(g.rows));
    for (size_t i = 0; i < genome.nodes.size(); ++i) {
        switch (genome.nodes[i].kind) {
            case neat::NodeKind::Input:
            case neat::NodeKind::Bias: top.push_back(static_cast<int>(i)); break;
            case neat::NodeKind::Output: bottom.push_back(static_cast<int>(i)); break;
            case neat::NodeKind::Hidden:
                hidden[static_cast<size_t>(std::clamp(depth[i], 1, max_hidden))].push_back(static_cast<int>(i));
                break;
        }
    }
    // Node order in `nodes` (and so the stable drawing order): top row, bottom row, hidden rows.
    std::vector<int> remap(genome.nodes.size(), -1);
    int in_k = 0, out_k = 0, hidden_k = 0;
    auto place = [&](int gi, int row, int k, int count) {
        const auto& ng = genome.nodes[static_cast<size_t>(gi)];
        GraphNode node;
        node.id = ng.id;
        node.kind = ng.kind;
        node.depth = row;
        node.x = slot_x(k, count);
        node.y = g.rows > 1 ? static_cast<float>(row) / static_cast<float>(out_row) : 0.0f;
        switch (ng.kind) {
            case neat::NodeKind::Input:
                node.label = in_k < static_cast<int>(layout.inputs.size())
                                 ? std::string(fx::input_info(layout.inputs[static_cast<size_t>(in_k)]).name)
                                 : "in" + std::to_string(in_k);
                ++in_k;
                break;
            case neat::NodeKind::Bias: node.label = "bias"; break;
            case neat::NodeKind::Output:
                node.label = out_k < static_cast<int>(layout.outputs.size())
                                 ? std::string(fx::output_info(layout.outputs[static_cast<size_t>(out_k)]).name)
                                 : std::string("out").append(std::to_string(out_k));
                ++out_k;
                break;
            case neat::NodeKind::Hidden: node.label = std::string("h").append(std::to_string(++hidden_k)); break;
        }
        remap[static_cast<size_t>(gi)] = static_cast<int>(g.nodes.size());
        g.nodes.push_back(std::move(node));
    };
    for (size_t k = 0; k < top.size(); ++k) place(top[k], 0, static_cast<int>(k), static_cast<int>(top.size()));
    for (size_t k = 0; k < bottom.size(); ++k) place(bottom[k], out_row, static_cast<int>(k), static_cast<int>(bottom.size()));
    for (int row = 1; row <= max_hidden; ++row) {
        auto& r = hidden[static_cast<size_t>(row)];
        std::sort(r.begin(), r.end(), [&](int a, int b) {
            return genome.nodes[static_cast<size_t>(a)].id < genome.nodes[static_cast<size_t>(b)].id;
        });
        for (size_t k = 0; k < r.size(); ++k) place(r[k], row, static_cast<int>(k), static_cast<int>(r.size()));
    }

    for (const auto& c : genome.connections) {
        auto in = index.find(c.in), out = index.find(c.out);
        if (in == index.end() || out == index.end()) continue;
        GraphEdge e;
        e.from = remap[static_cast<size_t>(in->second)];
        e.to = remap[static_cast<size_t>(out->second)];
        e.weight = c.weight;
        e.enabled = c.enabled;
        e.innovation = c.innovation;
        if (c.enabled && std::isfinite(c.weight)) g.max_abs_weight = std::max(g.max_abs_weight, std::abs(c.weight));
        g.edges.push_back(e);
    }
    if (order_rows) order_hidden_rows(g);
    return g;
}

int count_crossings(const GraphLayout& g, double min_abs_weight, bool include_disabled) {
    int n = 0;
    const auto shown = [&](const GraphEdge& e) {
        return (e.enabled || include_disabled) && std::isfinite(e.weight) && std::abs(e.weight) >= min_abs_weight;
    };
    for (size_t i = 0; i < g.edges.size(); ++i) {
        const GraphEdge& a = g.edges[i];
        if (!shown(a)) continue;
        for (size_t j = i + 1; j < g.edges.size(); ++j) {
            const GraphEdge& b = g.edges[j];
            if (!shown(b) || a.from == b.from || a.from == b.to || a.to == b.from || a.to == b.to) continue;
            n += segments_cross(g.nodes[static_cast<size_t>(a.from)], g.nodes[static_cast<size_t>(a.to)],
                                g.nodes[static_cast<size_t>(b.from)], g.nodes[static_cast<size_t>(b.to)]);
        }
    }
    return n;
}

double weighted_crossings(const GraphLayout& g) {
    double sum = 0;
    for (size_t i = 0; i < g.edges.size(); ++i) {
        const GraphEdge& a = g.edges[i];
        if (!a.enabled || !std::isfinite(a.weight)) continue;
        for (size_t j = i + 1; j < g.edges.size(); ++j) {
            const GraphEdge& b = g.edges[j];
            if (!b.enabled || !std::isfinite(b.weight) || a.from == b.from || a.from == b.to || a.to == b.from || a.to == b.to)
                continue;
            if (segments_cross(g.nodes[static_cast<size_t>(a.from)], g.nodes[static_cast<size_t>(a.to)],
                               g.nodes[static_cast<size_t>(b.from)], g.nodes[static_cast<size_t>(b.to)]))
                sum += std::min(std::abs(a.weight), std::abs(b.weight));
        }
    }
    return sum;
}

int edge_near(const GraphLayout& g, float px, float py, float radius, float width, float height,
              bool include_disabled, double min_abs_weight) {
    int best = -1;
    float best_d2 = radius * radius;
    for (size_t i = 0; i < g.edges.size(); ++i) {
        const auto& e = g.edges[i];
        if ((!e.enabled && !include_disabled) || !(std::abs(e.weight) >= min_abs_weight)) continue;
        const auto& a = g.nodes[static_cast<size_t>(e.from)];
        const auto& b = g.nodes[static_cast<size_t>(e.to)];
        const float ax = a.x * width, ay = a.y * height, bx = b.x * width, by = b.y * height;
        const float dx = bx - ax, dy = by - ay;
        const float len2 = dx * dx + dy * dy;
        float t = len2 > 0.0f ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0f;
        t = std::clamp(t, 0.0f, 1.0f);
        const float qx = ax + t * dx - px, qy = ay + t * dy - py;
        const float d2 = qx * qx + qy * qy;
        if (d2 <= best_d2) {
            best_d2 = d2;
            best = static_cast<int>(i);
        }
    }
    return best;
}

std::vector<double> drive_of(const GraphLayout& g, int target) {
    // Backwards from the target, node by node in reverse depth order (a feed-forward drawing has
    // no cycle; an edge that does not go down a row is left out, so one never loops).
    std::vector<double> d(g.nodes.size(), 0.0);
    if (target < 0 || static_cast<size_t>(target) >= g.nodes.size()) return d;
    d[static_cast<size_t>(target)] = 1.0;
    std::vector<size_t> order(g.nodes.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return g.nodes[a].y > g.nodes[b].y; });
    for (size_t n : order) {
        if (d[n] == 0.0) continue;
        for (const GraphEdge& e : g.edges) {
            if (!e.enabled || static_cast<size_t>(e.to) != n) continue;
            if (!(g.nodes[static_cast<size_t>(e.from)].y < g.nodes[n].y)) continue;
            d[static_cast<size_t>(e.from)] += d[n] * std::abs(e.weight);
        }
    }
    return d;
}

std::vector<bool> edges_driving(const GraphLayout& g, int target) {
    const std::vector<double> d = drive_of(g, target);
    std::vector<bool> out(g.edges.size(), false);
    for (size_t i = 0; i < g.edges.size(); ++i) {
        const GraphEdge& e = g.edges[i];
        out[i] = e.enabled && e.weight != 0.0 && d[static_cast<size_t>(e.to)] > 0.0 &&
                 g.nodes[static_cast<size_t>(e.from)].y < g.nodes[static_cast<size_t>(e.to)].y;
    }
    return out;
}

std::string output_summary(const GraphLayout& g, int target, std::string (*words)(std::string_view)) {
    if (target < 0 || static_cast<size_t>(target) >= g.nodes.size()) return "";
    const std::vector<double> d = drive_of(g, target);
    std::vector<size_t> sources;
    for (size_t i = 0; i < g.nodes.size(); ++i)
        if (g.nodes[i].kind == neat::NodeKind::Input && d[i] > 0.0) sources.push_back(i);
    std::sort(sources.begin(), sources.end(), [&](size_t a, size_t b) { return d[a] > d[b]; });
    const std::string name = words(g.nodes[static_cast<size_t>(target)].label);
    if (sources.empty()) return name + " is the same for every particle";
    const auto lower = [&](size_t i) {
        std::string w = words(g.nodes[i].label);
        if (w.size() > 1 && std::isupper(static_cast<unsigned char>(w[0])) && !std::isupper(static_cast<unsigned char>(w[1])))
            w[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(w[0])));
        return w;
    };
    std::string out = name + " depends ";
    if (sources.size() == 1) return out + "only on " + lower(sources[0]);
    out += "mostly on " + lower(sources[0]);
    if (d[sources[1]] >= 0.6 * d[sources[0]]) out += " and " + lower(sources[1]);
    return out;
}

}  // namespace neatfx::app
