// Genome <-> JSON (format in io/genome_json.h), strict validation with field-naming errors.
#include "io/genome_json.h"

#include "io/atomic_write.h"
#include "io/json_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <set>
#include <unordered_set>

namespace neatfx::io {

namespace {

using nlohmann::json;
using neat::NodeKind;

const char* kind_name(NodeKind k) {
    switch (k) {
        case NodeKind::Input: return "input";
        case NodeKind::Bias: return "bias";
        case NodeKind::Output: return "output";
        case NodeKind::Hidden: return "hidden";
    }
    return "hidden";
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    json_fail<GenomeJsonError>(where, what);
}

void require_object(const json& j, const std::string& where,
                    std::initializer_list<const char*> allowed) {
    if (!j.is_object()) fail(where, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it)
        if (std::none_of(allowed.begin(), allowed.end(),
                         [&](const char* a) { return it.key() == a; }))
            fail(where + "." + it.key(), "unknown field");
}

const json& field(const json& j, const std::string& where, const char* name) {
    const auto it = j.find(name);
    if (it == j.end()) fail(where + "." + name, "missing");
    return *it;
}

uint32_t get_u32(const json& j, const std::string& where) {
    if (!j.is_number_integer()) fail(where, "expected a non-negative integer");
    if (j.is_number_unsigned()) {
        const auto v = j.get<uint64_t>();
        if (v > std::numeric_limits<uint32_t>::max()) fail(where, "too large");
        return static_cast<uint32_t>(v);
    }
    const auto v = j.get<int64_t>();
    if (v < 0 || v > std::numeric_limits<uint32_t>::max()) fail(where, "out of range");
    return static_cast<uint32_t>(v);
}

bool get_bool(const json& j, const std::string& where) { return json_bool<GenomeJsonError>(j, where); }

/// Version 2 writes ids as 16 hex digits (64-bit markings do not survive a double, the only
/// number some JSON readers have); version 1 wrote small integers.
std::string id_text(uint64_t id) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
    return buf;
}

uint64_t get_id(const json& j, const std::string& where, int version) {
    if (version == 1) return get_u32(j, where);
    if (!j.is_string()) fail(where, "expected an id of 16 hex digits");
    const std::string& s = j.get_ref<const std::string&>();
    uint64_t v = 0;
    bool ok = s.size() == 16;
    for (const char c : s) {
        const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        ok = ok && d >= 0;
        v = (v << 4) | static_cast<uint64_t>(d < 0 ? 0 : d);
    }
    if (!ok) fail(where, "expected an id of 16 lower-case hex digits, got \"" + s.substr(0, 40) + "\"");
    return v;
}

int kind_rank(NodeKind k) {
    return k == NodeKind::Input ? 0 : k == NodeKind::Bias ? 1 : k == NodeKind::Output ? 2 : 3;
}

neat::Activation get_activation(const json& j, const std::string& where) {
    if (!j.is_string()) fail(where, "expected an activation name");
    const auto a = neat::activation_from_name(j.get<std::string>());
    if (!a) fail(where, "unknown activation \"" + j.get<std::string>() + "\"");
    return *a;
}

NodeKind get_kind(const json& j, const std::string& where) {
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        for (NodeKind k : {NodeKind::Input, NodeKind::Bias, NodeKind::Output, NodeKind::Hidden})
            if (s == kind_name(k)) return k;
    }
    fail(where, "expected one of input, bias, output, hidden");
}

/// Checks, in file order so errors name the index: unique node ids and innovations, connection
/// endpoints that exist, nothing feeding an input or bias, no two connections in -> out.
void check_references(const neat::Genome& g, const std::string& where) {
    std::unordered_map<neat::NodeId, NodeKind> kinds;
    for (size_t i = 0; i < g.nodes.size(); ++i)
        if (!kinds.emplace(g.nodes[i].id, g.nodes[i].kind).second)
            fail(where + ".nodes[" + std::to_string(i) + "].id",
                 "duplicate node id " + id_text(g.nodes[i].id));
    std::unordered_set<neat::Innovation> innovations;
    std::set<std::pair<neat::NodeId, neat::NodeId>> pairs;
    for (size_t i = 0; i < g.connections.size(); ++i) {
        const auto& c = g.connections[i];
        const std::string w = where + ".connections[" + std::to_string(i) + "]";
        if (!innovations.insert(c.innovation).second)
            fail(w + ".innovation", "duplicate innovation " + id_text(c.innovation));
        if (!kinds.count(c.in)) fail(w + ".in", "no node with id " + id_text(c.in));
        const auto out = kinds.find(c.out);
        if (out == kinds.end()) fail(w + ".out", "no node with id " + id_text(c.out));
        if (out->second == NodeKind::Input || out->second == NodeKind::Bias)
            fail(w + ".out", "a connection cannot feed an input or bias node");
        if (!pairs.insert({c.in, c.out}).second)
            fail(w, "duplicates another connection " + id_text(c.in) + " -> " + id_text(c.out));
    }
}

}  // namespace

json genome_to_json(const neat::Genome& g) {
    json nodes = json::array(), connections = json::array();
    for (const auto& n : g.nodes) {
        nodes.push_back({{"id", id_text(n.id)},
                         {"kind", kind_name(n.kind)},
                         {"activation", neat::activation_name(n.activation)}});
    }
    for (const auto& c : g.connections)
        connections.push_back({{"innovation", id_text(c.innovation)}, {"in", id_text(c.in)},
                               {"out", id_text(c.out)},
                               {"weight", c.weight}, {"enabled", c.enabled}});
    return {{"format", "neatfx.genome"},
            {"version", kGenomeFormatVersion},
            {"hidden_activation", neat::activation_name(g.hidden_activation)},
            {"output_activation", neat::activation_name(g.output_activation)},
            {"per_node_activation", g.per_node_activation},
            {"nodes", std::move(nodes)},
            {"connections", std::move(connections)}};
}

neat::Genome genome_from_json(const json& j, const std::string& where, bool feed_forward) {
    require_object(j, where,
                   {"format", "version", "hidden_activation", "output_activation",
                    "per_node_activation", "nodes", "connections"});
    const json& format = field(j, where, "format");
    if (!format.is_string() || format.get<std::string>() != "neatfx.genome")
        fail(where + ".format", "expected \"neatfx.genome\"");
    const uint32_t version = get_u32(field(j, where, "version"), where + ".version");
    if (version < 1 || version > static_cast<uint32_t>(kGenomeFormatVersion))
        fail(where + ".version", "unsupported version " + std::to_string(version) +
                                     " (this build reads 1 to " + std::to_string(kGenomeFormatVersion) + ")");
    const int v = static_cast<int>(version);

    neat::Genome g;
    g.hidden_activation =
        get_activation(field(j, where, "hidden_activation"), where + ".hidden_activation");
    g.output_activation =
        get_activation(field(j, where, "output_activation"), where + ".output_activation");
    g.per_node_activation =
        get_bool(field(j, where, "per_node_activation"), where + ".per_node_activation");

    const json& nodes = field(j, where, "nodes");
    if (!nodes.is_array()) fail(where + ".nodes", "expected an array");
    if (nodes.size() > kMaxGenomeNodes) fail(where + ".nodes", "too many nodes");
    for (size_t i = 0; i < nodes.size(); ++i) {
        const std::string w = where + ".nodes[" + std::to_string(i) + "]";
        require_object(nodes[i], w, {"id", "kind", "activation"});
        neat::NodeGene n;
        n.id = get_id(field(nodes[i], w, "id"), w + ".id", v);
        n.kind = get_kind(field(nodes[i], w, "kind"), w + ".kind");
        if (nodes[i].contains("activation"))
            n.activation = get_activation(nodes[i]["activation"], w + ".activation");
        g.nodes.push_back(n);
    }
    const json& conns = field(j, where, "connections");
    if (!conns.is_array()) fail(where + ".connections", "expected an array");
    if (conns.size() > kMaxGenomeConnections) fail(where + ".connections", "too many");
    for (size_t i = 0; i < conns.size(); ++i) {
        const std::string w = where + ".connections[" + std::to_string(i) + "]";
        require_object(conns[i], w, {"innovation", "in", "out", "weight", "enabled"});
        neat::ConnectionGene c;
        c.innovation = get_id(field(conns[i], w, "innovation"), w + ".innovation", v);
        c.in = get_id(field(conns[i], w, "in"), w + ".in", v);
        c.out = get_id(field(conns[i], w, "out"), w + ".out", v);
        const json& weight = field(conns[i], w, "weight");
        if (!weight.is_number() || !std::isfinite(weight.get<double>()))
            fail(w + ".weight", "not a finite number");
        c.weight = weight.get<double>();
        if (std::abs(c.weight) > kMaxGenomeWeight) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%g is out of range [-1e6, 1e6]", c.weight);
            fail(w + ".weight", buf);
        }
        c.enabled = get_bool(field(conns[i], w, "enabled"), w + ".enabled");
        g.connections.push_back(c);
    }
    check_references(g, where);
    // Version 1 kept nodes by id, inputs and outputs in column order among them; version 2 keeps
    // the input, bias and output nodes in file order (their column order), hidden nodes by id.
    if (v == 1)
        std::stable_sort(g.nodes.begin(), g.nodes.end(),
                         [](const auto& a, const auto& b) { return a.id < b.id; });
    std::stable_sort(g.nodes.begin(), g.nodes.end(), [](const auto& a, const auto& b) {
        const int ra = kind_rank(a.kind), rb = kind_rank(b.kind);
        return ra != rb ? ra < rb : (ra == 3 && a.id < b.id);
    });
    std::stable_sort(g.connections.begin(), g.connections.end(),
                     [](const auto& a, const auto& b) { return a.innovation < b.innovation; });
    if (feed_forward && neat::has_cycle(g))
        fail(where + ".connections", "the connections form a cycle (this genome must be feed-forward)");
    if (const std::string err = neat::check_genome(g, feed_forward); !err.empty())
        fail(where, "invalid genome: " + err);
    return g;
}

neat::Genome load_genome(const std::filesystem::path& path, bool feed_forward) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw GenomeJsonError(path.string() + ": cannot open");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw GenomeJsonError(readable_text(path.string() + ": not valid JSON: " + e.what()));
    }
    return genome_from_json(j, path.filename().string(), feed_forward);
}

void save_genome(const std::filesystem::path& path, const neat::Genome& genome) {
    if (std::string err = write_file_atomic(path, genome_to_json(genome).dump(2) + "\n");
        !err.empty())
        throw GenomeJsonError(err);
}

}  // namespace neatfx::io
