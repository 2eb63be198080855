// Genome JSON: round trip, strictness (errors name the field), and the shipped bench genomes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/genome_json.h"
#include "net/program.h"

namespace neatfx::io {
namespace {

using nlohmann::json;

neat::Genome sample_genome() {
    neat::Genome g;
    g.hidden_activation = neat::Activation::Sine;
    g.output_activation = neat::Activation::Ramp;
    g.per_node_activation = true;
    g.add_node({0, neat::NodeKind::Input, neat::Activation::Identity});
    g.add_node({1, neat::NodeKind::Bias, neat::Activation::Identity});
    g.add_node({2, neat::NodeKind::Output, neat::Activation::Tanh});
    g.add_node({7, neat::NodeKind::Hidden, neat::Activation::Gaussian});
    g.add_connection({0, 0, 7, 0.25, true});
    g.add_connection({1, 7, 2, -1.5, true});
    g.add_connection({2, 1, 2, 0.125, false});
    return g;
}

/// The message genome_from_json throws for `j`, or "" if it does not throw.
std::string error_of(const json& j) {
    try {
        genome_from_json(j);
    } catch (const GenomeJsonError& e) {
        return e.what();
    }
    return "";
}

TEST(GenomeJson, RoundTrips) {
    const neat::Genome g = sample_genome();
    const neat::Genome back = genome_from_json(genome_to_json(g));
    EXPECT_EQ(neat::genome_hash(back), neat::genome_hash(g));
}

TEST(GenomeJson, ErrorsNameTheField) {
    const json good = genome_to_json(sample_genome());
    json j = good;
    j["nodes"][1]["kind"] = "sideways";
    EXPECT_NE(error_of(j).find("genome.nodes[1].kind"), std::string::npos) << error_of(j);
    j = good;
    j["connections"][0]["weight"] = "heavy";
    EXPECT_NE(error_of(j).find("genome.connections[0].weight"), std::string::npos);
    j = good;
    j["hidden_activation"] = "sinc";
    EXPECT_NE(error_of(j).find("genome.hidden_activation"), std::string::npos);
    j = good;
    j.erase("nodes");
    EXPECT_NE(error_of(j).find("genome.nodes: missing"), std::string::npos);
    j = good;
    j["colour"] = 3;
    EXPECT_NE(error_of(j).find("genome.colour: unknown field"), std::string::npos);
    j = good;
    j["connections"][1]["out"] = "0000000000000063";  // no such node
    EXPECT_NE(error_of(j).find("genome.connections[1].out: no node with id 0000000000000063"), std::string::npos)
        << error_of(j);
    j = good;
    j["connections"][1]["out"] = 99;  // version 2 ids are hex strings
    EXPECT_NE(error_of(j).find("genome.connections[1].out: expected an id of 16 hex digits"), std::string::npos)
        << error_of(j);
    j = good;
    j["connections"][0]["in"] = -1;
    EXPECT_NE(error_of(j).find("genome.connections[0].in"), std::string::npos);
    j = good;
    j["version"] = 3;
    EXPECT_NE(error_of(j).find("genome.version: unsupported version 3"), std::string::npos) << error_of(j);
    EXPECT_NE(error_of(json::array()).find("expected an object"), std::string::npos);
}

TEST(GenomeJson, VersionOneWithSmallIntegerIdsStillLoads) {
    json j = genome_to_json(sample_genome());
    j["version"] = 1;
    for (auto& n : j["nodes"]) n["id"] = std::stoull(n["id"].get<std::string>(), nullptr, 16);
    for (auto& c : j["connections"])
        for (const char* k : {"innovation", "in", "out"}) c[k] = std::stoull(c[k].get<std::string>(), nullptr, 16);
    EXPECT_EQ(genome_from_json(j), sample_genome());
    EXPECT_EQ(genome_to_json(sample_genome())["nodes"][3]["id"], "0000000000000007");
}

TEST(GenomeJson, SaveThenLoad) {
    const auto path = std::filesystem::temp_directory_path() / "neatfx_test_genome.json";
    save_genome(path, sample_genome());
    EXPECT_EQ(neat::genome_hash(load_genome(path)), neat::genome_hash(sample_genome()));
    std::filesystem::remove(path);
    EXPECT_THROW(load_genome(path), GenomeJsonError);
}

TEST(GenomeJson, BenchGenomesLoadAndCompileWithoutPruning) {
    const std::filesystem::path dir = std::filesystem::path(NEATFX_SOURCE_DIR) / "bench/genomes";
    struct Expect { const char* name; int hidden; int min_conn, max_conn; };
    for (const Expect e : {Expect{"small", 4, 18, 22}, Expect{"medium", 16, 55, 65},
                           Expect{"large", 48, 190, 210}}) {
        const neat::Genome g = load_genome(dir / (std::string(e.name) + ".json"), true);
        EXPECT_EQ(g.num_inputs(), 4) << e.name;
        EXPECT_EQ(g.num_outputs(), 6) << e.name;
        EXPECT_EQ(g.num_hidden(), e.hidden) << e.name;
        EXPECT_GE(g.num_enabled_connections(), e.min_conn) << e.name;
        EXPECT_LE(g.num_enabled_connections(), e.max_conn) << e.name;
        const net::Program p = net::compile(g, net::generic_names());
        EXPECT_EQ(p.pruned_nodes, 0u) << e.name;
        EXPECT_EQ(p.nodes.size(), static_cast<size_t>(e.hidden + 6)) << e.name;
    }
}

}  // namespace
}  // namespace neatfx::io
