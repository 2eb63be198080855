// The session breeds with the one model operator (evo/breed.h) that the CLI and the C API use,
// and its markings mean the same in every session: effects evolved apart can be crossed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "evo/breed.h"
#include "evo/descriptor.h"
#include "evo/designer_model.h"
#include "evo/variation.h"
#include "iec/session.h"
#include "io/effect_file.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

/// Every (innovation -> endpoints) and (node id -> kind) of every candidate of every generation.
struct Markings {
    std::map<neat::Innovation, std::pair<neat::NodeId, neat::NodeId>> connections;
    std::map<neat::NodeId, neat::NodeKind> nodes;
    int clashes = 0;  ///< a marking seen standing for two structures

    void add(const neat::Genome& g) {
        for (const auto& c : g.connections) {
            const auto [it, fresh] = connections.try_emplace(c.innovation, c.in, c.out);
            if (!fresh && it->second != std::make_pair(c.in, c.out)) ++clashes;
        }
        for (const auto& n : g.nodes) {
            const auto [it, fresh] = nodes.try_emplace(n.id, n.kind);
            if (!fresh && it->second != n.kind) ++clashes;
        }
    }
};

/// 30 generations, each bred from one candidate picked by the session's own seed.
Session evolved(uint64_t seed, Markings& seen) {
    Session s(seed, fx::EffectClass::Generic);
    EvolutionSettings e = s.evolution();
    e.mutation.add_node_prob = 0.3;  // grow enough structure to collide if markings were local
    e.mutation.add_connection_prob = 0.4;
    s.set_evolution(e);
    Rng pick(seed * 7 + 1);
    for (int g = 0; g < 30; ++g) {
        for (const auto& c : s.candidates()) seen.add(c.effect->genome);
        EXPECT_EQ(s.select(static_cast<int>(pick.below(kCandidates))), "");
        EXPECT_EQ(s.new_generation(), "");
    }
    for (const auto& c : s.candidates()) seen.add(c.effect->genome);
    return s;
}

TEST(SessionBreeding, TwoSessionsNeverUseOneMarkingForTwoStructuresAndCrossAligned) {
    Markings seen;
    const Session a = evolved(101, seen), b = evolved(202, seen);
    EXPECT_EQ(seen.clashes, 0);
    EXPECT_GT(seen.connections.size(), 60u);
    // The best of each (the kept parents) share the minimal genes and perhaps some splits: every
    // connection they share by endpoints must share its innovation, so crossover aligns it.
    const neat::Genome& ga = a.candidate(0).effect->genome;
    const neat::Genome& gb = b.candidate(0).effect->genome;
    ASSERT_GT(ga.num_hidden() + gb.num_hidden(), 4);
    std::set<neat::Innovation> shared_by_endpoints, shared_by_marking;
    for (const auto& ca : ga.connections)
        for (const auto& cb : gb.connections) {
            if (ca.in == cb.in && ca.out == cb.out) shared_by_endpoints.insert(ca.innovation);
            if (ca.innovation == cb.innovation) shared_by_marking.insert(ca.innovation);
        }
    EXPECT_EQ(shared_by_endpoints, shared_by_marking);
    EXPECT_GE(shared_by_marking.size(), 12u);  // the genes between the ports both have
    const evo::EffectAsset child = evo::cross(a.candidate(0), b.candidate(0), 9);
    EXPECT_EQ(fx::check_effect(child.effect.get()), "");
    for (const neat::Innovation inno : shared_by_marking)
        EXPECT_GE(child.effect->genome.connection_index(inno), 0) << "a shared gene lost";
}

TEST(SessionBreeding, TheSessionsOffspringAreTheModelsForTheSameParentAndSeed) {
    Session s(7, fx::EffectClass::Beam);
    s.select(3);
    Rng rng = s.state().rng;  // the generator new_generation draws the operator's seed from
    ASSERT_EQ(s.new_generation(), "");
    const evo::EffectAsset& parent = s.candidate(0);  // kept: the pick itself
    const std::vector<evo::EffectAsset> kids =
        evo::editor_offspring(std::span(&parent, 1), kCandidates - 1, s.evolution(), rng.next());
    ASSERT_EQ(kids.size(), static_cast<size_t>(kCandidates - 1));
    for (int slot = 1; slot < kCandidates; ++slot)
        EXPECT_EQ(kids[static_cast<size_t>(slot - 1)], s.candidate(slot)) << "slot " << slot;
}

TEST(SessionBreeding, TheSliderGalleryRunsFromOneCandidateToTheOtherAsOneUndoStep) {
    Session s(9, fx::EffectClass::Generic);
    s.select(2);
    ASSERT_EQ(s.new_generation(), "");  // a parent and its offspring: relatives, as a designer's are
    const int before = s.current();
    const evo::EffectAsset from = s.candidate(0), to = s.candidate(5);
    Rng rng = s.state().rng;  // the generator the slider draws its seed from
    const uint64_t seed = rng.next();
    ASSERT_EQ(s.slider(0, 5), "");
    EXPECT_EQ(s.generation(s.current()).parent, before);
    EXPECT_EQ(s.generation(s.current()).bred_from, (std::vector<int>{0, 5}));
    EXPECT_EQ(s.candidate(0), from);  // the ends are the two candidates exactly
    EXPECT_EQ(s.candidate(kCandidates - 1), to);
    std::set<std::string> ids;
    for (int k = 0; k < kCandidates; ++k) {
        ids.insert(s.candidate(k).lineage.id);
        EXPECT_EQ(fx::check_effect(s.candidate(k).effect.get()), "") << k;
        if (k > 0 && k + 1 < kCandidates)  // the points between: the model's blend for the session's seed
            EXPECT_EQ(s.candidate(k), evo::blend(from, to, k / 8.0, seed + static_cast<uint64_t>(k))) << k;
    }
    EXPECT_EQ(ids.size(), static_cast<size_t>(kCandidates));
    EXPECT_NE(s.label(s.current()).find("slider from 1 to 6"), std::string::npos) << s.label(s.current());
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), before);
}

TEST(SessionBreeding, TheSlidersCellsFollowTheSelection) {
    Session s(11, fx::EffectClass::Plane);
    EXPECT_EQ(s.slider_cells(), std::vector<int>{});
    s.select(0);
    EXPECT_EQ(s.slider_cells(), std::vector<int>{}) << "candidate 1 alone: the slider aims";
    s.select(6);
    EXPECT_EQ(s.slider_cells(), (std::vector<int>{0, 6}));
    s.toggle_select(2);
    EXPECT_EQ(s.slider_cells(), (std::vector<int>{6, 2}));
    s.toggle_select(4);
    EXPECT_EQ(s.slider_cells(), (std::vector<int>{6, 2, 4})) << "three: a plane";
}

TEST(SessionBreeding, ThePlaneSpansThreeCandidatesAsOneUndoStep) {
    Session s(12, fx::EffectClass::Generic);
    s.select(4);
    ASSERT_EQ(s.new_generation(), "");  // relatives, as a designer's are
    const int before = s.current();
    const evo::EffectAsset a = s.candidate(0), b = s.candidate(3), c = s.candidate(7);
    Rng rng = s.state().rng;
    const uint64_t seed = rng.next();
    ASSERT_EQ(s.plane(0, 3, 7), "");
    EXPECT_EQ(s.generation(s.current()).bred_from, (std::vector<int>{0, 3, 7}));
    EXPECT_EQ(s.candidate(0), a);  // the three corners are the three exactly
    EXPECT_EQ(s.candidate(2), b);
    EXPECT_EQ(s.candidate(6), c);
    const evo::EffectAsset* parts[] = {&a, &b, &c};
    const double centre[] = {0.25, 0.375, 0.375}, far_corner[] = {0.0, 0.5, 0.5}, top[] = {0.5, 0.5, 0.0};
    EXPECT_EQ(s.candidate(4), evo::blend(parts, centre, seed + 4));
    EXPECT_EQ(s.candidate(8), evo::blend(parts, far_corner, seed + 8)) << "the bottom right: midway from b to c";
    EXPECT_EQ(s.candidate(1), evo::blend(parts, top, seed + 1)) << "the top edge: midway from a to b";
    std::set<std::string> ids;
    for (int k = 0; k < kCandidates; ++k) ids.insert(s.candidate(k).lineage.id);
    EXPECT_EQ(ids.size(), static_cast<size_t>(kCandidates));
    EXPECT_NE(s.label(s.current()).find("plane of 1, 4 and 8"), std::string::npos) << s.label(s.current());
    EXPECT_EQ(s.plane(0, 0, 5), "a plane needs three different candidates");
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), before);
}

TEST(SessionBreeding, TheSliderAimsWhereThePicksPointOnceTheModelIsTrusted) {
    Session s(13, fx::EffectClass::Generic);
    const SessionState was = s.state();
    EXPECT_NE(s.aimed_slider().find("cannot aim yet"), std::string::npos) << "no picks yet";
    EXPECT_EQ(s.state().generations.size(), was.generations.size());
    // A designer after one effect picks the closest of each nine, until the model trusts itself.
    const evo::Descriptor want = evo::describe(evo::editor_reset(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic), {}, 1, 99)[0].effect);
    bool trusted = false;
    for (int g = 0; g < 12 && !trusted; ++g) {
        int best = 0;
        double best_d = 1e300;
        for (int k = 0; k < kCandidates; ++k) {
            const double d = evo::descriptor_distance(evo::describe(s.candidate(k).effect), want);
            if (d < best_d) best_d = d, best = k;
        }
        ASSERT_EQ(s.select(best), "");
        ASSERT_EQ(s.new_generation(), "");
        trusted = evo::listen_to(s.galleries()).model.trusted();
    }
    ASSERT_TRUE(trusted) << "the model never trusted itself in 12 generations of a consistent designer";
    const evo::Listening listening = evo::listen_to(s.galleries());
    const evo::EffectAsset from = s.candidate(0);
    evo::BreedSettings b = s.evolution();
    b.pins.assign(s.pins().begin(), s.pins().end());
    Rng rng = s.state().rng;
    const std::optional<evo::EffectAsset> to = evo::aimed_mutant(from, b, listening, rng.next());
    ASSERT_TRUE(to.has_value());
    ASSERT_EQ(s.aimed_slider(), "");
    EXPECT_EQ(s.candidate(0), from);
    EXPECT_EQ(s.candidate(kCandidates - 1), *to) << "the far end: the pool's candidate the model likes best";
    EXPECT_EQ(*evo::dud_reason(evo::describe(to->effect)), '\0');
    EXPECT_NE(s.label(s.current()).find("toward your aim"), std::string::npos) << s.label(s.current());
}

TEST(SessionBreeding, TheSliderRefusesBadSlotsAndRejectedCandidatesAndChangesNothing) {
    Session s(10, fx::EffectClass::Beam);
    ASSERT_EQ(s.toggle_reject(4), "");
    const SessionState was = s.state();
    EXPECT_EQ(s.slider(3, 3), "a slider needs two different candidates");
    EXPECT_EQ(s.slider(-1, 2), "no candidate 0 (the nine are 1..9)");
    EXPECT_EQ(s.slider(0, 9), "no candidate 10 (the nine are 1..9)");
    EXPECT_EQ(s.slider(0, 4), "candidate 5 is rejected: take it back first");
    EXPECT_EQ(s.state().generations.size(), was.generations.size());
    for (int w = 0; w < 4; ++w) EXPECT_EQ(s.state().rng.s[w], was.rng.s[w]) << "the generator moved";
}

TEST(SessionBreeding, TheCliOffspringAreTheSessionsAtTheDefaultSettings) {
    // `neatfx offspring --seed N` and the session's new generation give the same files for the
    // same parent, seed and (default) evolution settings.
    const auto dir = testing::temp_dir("cli_child");
    Session s(8, fx::EffectClass::Trail);
    s.select(5);
    Rng rng = s.state().rng;
    ASSERT_EQ(s.new_generation(), "");
    ASSERT_EQ(s.evolution(), EvolutionSettings{});
    ASSERT_EQ(s.save_candidate(0, dir / "parent.neatfx"), "");
    const uint64_t seed = rng.next();
    const std::string cmd = std::string(NEATFX_BINARY) + " offspring " + (dir / "parent.neatfx").string() +
                            " --seed " + std::to_string(seed) + " -o " + (dir / "kids").string() + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    for (int slot = 1; slot < kCandidates; ++slot)
        EXPECT_EQ(io::load_effect(dir / "kids" / ("offspring_" + std::to_string(slot) + ".neatfx")), s.candidate(slot))
            << "slot " << slot;
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace neatfx::iec
