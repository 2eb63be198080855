// The interactive-evolution session (iec/session.h): new generation, reset, selection, undo,
// redo, branching, seeding from a file, settings, refine mode, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "iec/session.h"
#include "iec/session_file.h"
#include "evo/breed.h"
#include "evo/descriptor.h"
#include "evo/variation.h"
#include "io/effect_file.h"
#include "neat/markings.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

using testing::hidden_ids;
using testing::innovations;

void expect_minimal(const evo::EffectAsset& f, fx::EffectClass cls) {
    EXPECT_EQ(fx::check_effect(f.effect.get()), "");
    EXPECT_EQ(f.effect->cls, cls);
    EXPECT_EQ(f.effect->genome.num_hidden(), 0);
    const auto layout = fx::effect_layout(f.effect.get()).minimal();
    const int connections = (layout.num_inputs() + 1) * layout.num_outputs();
    EXPECT_EQ(static_cast<int>(f.effect->genome.connections.size()), connections);
    EXPECT_EQ(f.effect->genome.num_enabled_connections(), connections);
    EXPECT_TRUE(f.lineage.parents.empty());
    EXPECT_EQ(f.lineage.generation, 0u);
    EXPECT_EQ(f.lineage.id.size(), 16u);
}

EvolutionSettings with_add_node_always(const Session& s) {
    EvolutionSettings e = s.evolution();
    e.mutation.add_node_prob = 1.0;
    e.mutation.activation_change_prob = 0.0;
    return e;
}

TEST(Session, StartsWithNineRandomMinimalCandidatesOfItsClass) {
    const Session s(11, fx::EffectClass::Trail);
    ASSERT_EQ(s.generation_count(), 1);
    EXPECT_EQ(s.current(), 0);
    EXPECT_FALSE(s.can_undo());
    EXPECT_FALSE(s.can_redo());
    EXPECT_FALSE(s.dirty());
    std::set<std::string> ids;
    for (const auto& c : s.candidates()) {
        expect_minimal(c, fx::EffectClass::Trail);
        ids.insert(c.lineage.id);
    }
    EXPECT_EQ(ids.size(), 9u);
    EXPECT_EQ(s.label(0), "Gen 0 (random)");
}

TEST(Session, NewGenerationWithNothingSelectedIsRefusedWithAMessage) {
    Session s(1);
    EXPECT_EQ(s.new_generation(), "select a candidate first");
    EXPECT_EQ(s.generation_count(), 1);
    EXPECT_EQ(s.revision(), 0u);
}

TEST(Session, NewGenerationGivesNineValidOffspringOfTheSelectedParent) {
    Session s(2);
    ASSERT_EQ(s.select(4), "");
    const evo::EffectAsset parent = s.candidate(4);
    ASSERT_EQ(s.new_generation(), "");
    ASSERT_EQ(s.generation_count(), 2);
    EXPECT_EQ(s.current(), 1);
    EXPECT_EQ(s.generation(1).parent, 0);
    EXPECT_EQ(s.generation(1).origin, Origin::Offspring);
    EXPECT_EQ(s.generation(1).bred_from, std::vector<int>{4});
    EXPECT_TRUE(s.selection().empty());
    EXPECT_EQ(s.label(1), "Gen 1 (from 0)");
    for (int k = 1; k < kCandidates; ++k) {
        const evo::EffectAsset& c = s.candidate(k);
        EXPECT_EQ(fx::check_effect(c.effect.get()), "") << k;
        EXPECT_FALSE(neat::has_cycle(c.effect->genome));
        EXPECT_EQ(c.effect->cls, parent.effect->cls);
        // A mutant's one parent, or a reset immigrant's two (the parent and a fresh candidate).
        EXPECT_LE(c.lineage.parents.size(), 2u);
        EXPECT_EQ(std::count(c.lineage.parents.begin(), c.lineage.parents.end(), parent.lineage.id), 1);
        EXPECT_EQ(c.lineage.generation, 1u);
        EXPECT_NE(c.effect, parent.effect) << k;
    }
}

TEST(Session, KeepParentOnPutsTheParentUnchangedInSlotZero) {
    Session s(3);
    ASSERT_TRUE(s.evolution().keep_parent);  // the default
    s.select(6);
    const evo::EffectAsset parent = s.candidate(6);
    s.new_generation();
    EXPECT_EQ(io::effect_to_json(s.candidate(0)), io::effect_to_json(parent));
}

TEST(Session, KeepParentOffMakesAllNineOffspring) {
    Session s(3);
    EvolutionSettings e = s.evolution();
    e.keep_parent = false;
    ASSERT_EQ(s.set_evolution(e), "");
    s.select(6);
    const evo::EffectAsset parent = s.candidate(6);
    s.new_generation();
    for (const auto& c : s.candidates()) {
        EXPECT_NE(c.lineage.id, parent.lineage.id);
        // A mutant's one parent, or a reset immigrant's two (the parent and a fresh candidate).
        ASSERT_FALSE(c.lineage.parents.empty());
        EXPECT_LE(c.lineage.parents.size(), 2u);
        EXPECT_EQ(std::count(c.lineage.parents.begin(), c.lineage.parents.end(), parent.lineage.id), 1);
        EXPECT_NE(c.effect, parent.effect);
    }
}

/// The ids of `g`'s input and output nodes.
std::set<neat::NodeId> ports(const neat::Genome& g) {
    std::set<neat::NodeId> out;
    for (const auto& n : g.nodes)
        if (n.kind == neat::NodeKind::Input || n.kind == neat::NodeKind::Output) out.insert(n.id);
    return out;
}

/// For each hidden node of `g` that `parent` lacks, the connection it split: the one (a, b) of
/// `g` with edges a -> h -> b and h == split_node_id(innovation of (a, b), 0).
std::map<neat::NodeId, neat::Innovation> new_splits(const neat::Genome& g, const neat::Genome& parent) {
    std::map<neat::NodeId, neat::Innovation> out;
    for (const auto& into : g.connections)
        for (const auto& from : g.connections) {
            const neat::NodeId h = into.out;
            if (from.in != h || parent.node_index(h) >= 0) continue;
            const neat::Innovation split = neat::connection_innovation(into.in, from.out);
            if (g.connection_index(split) >= 0 && h == neat::split_node_id(split, 0)) out[h] = split;
        }
    return out;
}

TEST(Session, OffspringSplittingTheSameConnectionShareTheNodeIdAndInnovations) {
    // Over a few sessions of plane offspring (20 connections to split, 8 offspring each), every
    // new node is named by the connection it split: one split, one node id and one pair of
    // innovations, whichever offspring made it; different splits differ.
    size_t splits = 0, shared = 0;
    for (uint64_t seed = 4; seed < 10; ++seed) {
        Session s(seed, fx::EffectClass::Plane);
        ASSERT_EQ(s.set_evolution(with_add_node_always(s)), "");
        s.select(0);
        const neat::Genome parent = s.candidate(0).effect->genome;
        s.new_generation();
        std::map<neat::Innovation, int> seen;  // split connection -> offspring that made it
        for (int k = 1; k < kCandidates; ++k) {
            const neat::Genome& g = s.candidate(k).effect->genome;
            const auto made = new_splits(g, parent);
            if (ports(g) == ports(parent)) {  // (a port that goes takes or renames its edges)
                EXPECT_EQ(made.size(), hidden_ids(g).size()) << "a new node not named by its split, offspring " << k;
            }
            for (const auto& [h, split] : made) {
                for (const auto& c : g.connections) {
                    if (c.out == h) {
                        EXPECT_EQ(c.innovation, neat::connection_innovation(c.in, h));
                    }
                    if (c.in == h) {
                        EXPECT_EQ(c.innovation, neat::connection_innovation(h, c.out));
                    }
                }
                ++splits;
                shared += seen[split]++ > 0;
            }
        }
    }
    EXPECT_GT(splits, 12u) << "add node at probability 1 split too few connections";
    EXPECT_GT(shared, 0u) << "no two offspring split the same connection in these sessions";
}

TEST(Session, AllOffspringSplittingTheOnlyConnectionGetTheSameMarkingsInEveryGeneration) {
    Session s(5);
    ASSERT_EQ(s.set_evolution(with_add_node_always(s)), "");
    ASSERT_EQ(s.load_effect_as_seed(testing::one_connection_effect(fx::EffectClass::Generic, 9)), "");
    const neat::Genome seed = s.candidate(0).effect->genome;
    neat::Innovation only = 0;
    for (const auto& c : seed.connections)
        if (c.enabled) only = c.innovation;
    const neat::NodeId expected = neat::split_node_id(only, 0);
    const auto check = [&](const char* when) {
        int split = 0;
        for (int k = 1; k < kCandidates; ++k) {
            const neat::Genome& g = s.candidate(k).effect->genome;
            const auto made = new_splits(g, seed);
            if (ports(g) == ports(seed)) {
                EXPECT_EQ(made.size(), hidden_ids(g).size()) << when << ", offspring " << k;
            }
            for (const auto& [h, from] : made)
                if (from == only) {
                    ++split;
                    EXPECT_EQ(h, expected) << when << ", offspring " << k;
                }
        }
        EXPECT_GE(split, 2) << when;
    };
    check("first generation");
    // The same split in a later generation is the same structure: the same markings again
    // (markings come from content, neat/markings.h, not from when the mutation happened).
    s.select(0);  // the seed, kept unchanged
    s.new_generation();
    check("second generation");
}

TEST(Session, SeveralSelectedParentsGiveCrossoversAndMutantsOfEach) {
    Session s(6);
    s.set_evolution(with_add_node_always(s));
    s.select(0);
    s.new_generation();
    int a = -1, b = -1;  // two offspring with different hidden nodes
    for (int k = 1; k < kCandidates && b < 0; ++k)
        for (int m = k + 1; m < kCandidates && b < 0; ++m) {
            const auto ha = hidden_ids(s.candidate(k).effect->genome), hb = hidden_ids(s.candidate(m).effect->genome);
            if (ha.size() == 1 && hb.size() == 1 && ha != hb) a = k, b = m;
        }
    ASSERT_GE(b, 0);
    const neat::NodeId ha = *hidden_ids(s.candidate(a).effect->genome).begin();
    const neat::NodeId hb = *hidden_ids(s.candidate(b).effect->genome).begin();
    const std::string ida = s.candidate(a).lineage.id, idb = s.candidate(b).lineage.id;
    s.set_evolution(EvolutionSettings{});  // default rates
    s.select(a);
    s.select(b, /*additive=*/true);
    ASSERT_EQ(s.new_generation(), "");
    EXPECT_EQ(s.label(2), "Gen 2 (from 1, 2 parents)");
    EXPECT_EQ(s.candidate(0).lineage.id, ida);  // the first selected parent is kept
    int crossed = 0, of_a = 0, of_b = 0;
    for (int k = 1; k < kCandidates; ++k) {
        const auto& c = s.candidate(k);
        const auto hidden = hidden_ids(c.effect->genome);
        const std::set<std::string> parents(c.lineage.parents.begin(), c.lineage.parents.end());
        if (parents == std::set<std::string>{ida, idb}) {
            ++crossed;
            EXPECT_TRUE(hidden.count(ha) && hidden.count(hb)) << "crossover " << k << " lacks a parent's node";
        } else if (parents.size() == 2 && (parents.count(ida) + parents.count(idb)) == 1) {
            // A reset immigrant: one parent crossed with a fresh reset candidate.
        } else if (parents == std::set<std::string>{ida}) {
            ++of_a;
            EXPECT_TRUE(hidden.count(ha)) << k;
        } else {
            EXPECT_EQ(parents, std::set<std::string>{idb}) << k;
            ++of_b;
            EXPECT_TRUE(hidden.count(hb)) << k;
        }
        EXPECT_EQ(c.lineage.generation, 2u);
        EXPECT_EQ(fx::check_effect(c.effect.get()), "");
        EXPECT_FALSE(neat::has_cycle(c.effect->genome));
    }
    EXPECT_GE(crossed, 1);
    EXPECT_GE(of_a, 1);
    EXPECT_GE(of_b, 1);
}

TEST(Session, ResetGivesNineFreshMinimalCandidatesOfTheChosenClassAsANewRoot) {
    Session s(7);
    s.select(1);
    s.new_generation();
    std::set<std::string> before;
    for (const auto& c : s.candidates()) before.insert(c.lineage.id);
    ASSERT_EQ(s.set_class(fx::EffectClass::Plane), "");
    EXPECT_EQ(s.candidate(0).effect->cls, fx::EffectClass::Generic);  // until the reset
    ASSERT_EQ(s.reset(), "");
    EXPECT_EQ(s.current(), 2);
    EXPECT_EQ(s.generation(2).parent, -1);
    EXPECT_EQ(s.generation(2).origin, Origin::Random);
    EXPECT_EQ(s.label(2), "Gen 2 (random)");
    for (const auto& c : s.candidates()) {
        expect_minimal(c, fx::EffectClass::Plane);
        EXPECT_FALSE(before.count(c.lineage.id));
    }
    ASSERT_EQ(s.undo(), "");  // reset is undoable
    EXPECT_EQ(s.current(), 1);
}

// The editor's class choice (Effect tab, Reset): nine of the new class with its defaults, and one
// undo gives back the nine and the class before, so a later reset is of that class again.
TEST(Session, ResetAsAnotherClassIsOneUndoStepThatTakesBackTheClass) {
    Session s(12);
    const std::vector<evo::EffectAsset> before(s.candidates().begin(), s.candidates().end());
    for (const fx::EffectClass cls : {fx::EffectClass::Beam, fx::EffectClass::Trail, fx::EffectClass::Plane}) {
        ASSERT_EQ(s.reset_as(cls), "");
        EXPECT_EQ(s.cls(), cls);
        EXPECT_EQ(s.settings(), fx::default_settings(cls));
        for (const auto& c : s.candidates()) expect_minimal(c, cls);
    }
    EXPECT_EQ(s.generation_count(), 4);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.cls(), fx::EffectClass::Trail);
    ASSERT_EQ(s.undo(), "");
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 0);
    EXPECT_EQ(s.cls(), fx::EffectClass::Generic);
    EXPECT_TRUE(std::equal(before.begin(), before.end(), s.candidates().begin()));
    ASSERT_EQ(s.reset(), "");
    for (const auto& c : s.candidates()) EXPECT_EQ(c.effect->cls, fx::EffectClass::Generic);
    EXPECT_NE(s.reset_as(static_cast<fx::EffectClass>(9)), "");
}

TEST(Session, ResetDrawsHiddenActivationsFromTheAllowedSet) {
    Session s(8);
    EvolutionSettings e = s.evolution();
    e.mutation.allowed_activations = {neat::Activation::Gaussian, neat::Activation::Abs};
    ASSERT_EQ(s.set_evolution(e), "");
    s.reset();
    for (const auto& c : s.candidates()) {
        const auto act = c.effect->genome.hidden_activation;
        EXPECT_TRUE(act == neat::Activation::Gaussian || act == neat::Activation::Abs);
    }
}

TEST(Session, UndoReturnsToThePreviousGenerationWithItsSelectionAndRedoRestores) {
    Session s(9);
    s.select(2);
    s.new_generation();  // gen 1
    s.select(5);
    s.toggle_select(6);
    const auto gen1 = io::effect_to_json(s.candidate(3));
    s.new_generation();  // gen 2
    s.select(8);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 1);
    EXPECT_EQ(std::vector<int>(s.selection().begin(), s.selection().end()), (std::vector<int>{5, 6}));
    EXPECT_EQ(io::effect_to_json(s.candidate(3)), gen1);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 0);
    EXPECT_EQ(std::vector<int>(s.selection().begin(), s.selection().end()), std::vector<int>{2});
    EXPECT_FALSE(s.can_undo());
    EXPECT_EQ(s.undo(), "nothing to undo");
    ASSERT_EQ(s.redo(), "");
    ASSERT_EQ(s.redo(), "");
    EXPECT_EQ(s.current(), 2);
    EXPECT_EQ(std::vector<int>(s.selection().begin(), s.selection().end()), std::vector<int>{8});
    EXPECT_FALSE(s.can_redo());
    EXPECT_EQ(s.redo(), "nothing to redo");
    // A new generation after undo clears redo but loses nothing: the tree branches.
    s.undo();
    s.new_generation();
    EXPECT_FALSE(s.can_redo());
    EXPECT_EQ(s.children(1), (std::vector<int>{2, 3}));
}

TEST(Session, GoToAnEarlierGenerationThenNewGenerationBranchesTheTree) {
    Session s(10);
    s.select(0);
    s.new_generation();  // 1
    s.select(0);
    s.new_generation();  // 2
    ASSERT_EQ(s.go_to(0), "");
    EXPECT_EQ(s.current(), 0);
    s.select(4);
    ASSERT_EQ(s.new_generation(), "");
    EXPECT_EQ(s.current(), 3);
    EXPECT_EQ(s.generation(3).parent, 0);
    EXPECT_EQ(s.children(0), (std::vector<int>{1, 3}));
    EXPECT_EQ(s.children(1), std::vector<int>{2});
    const auto list = s.history_list();
    ASSERT_EQ(list.size(), 4u);
    EXPECT_EQ(list[2].depth, 2);
    EXPECT_EQ(list[3].depth, 1);
    EXPECT_EQ(list[3].label, "Gen 3 (from 0)");
    EXPECT_TRUE(list[3].current);
    EXPECT_FALSE(list[2].current);
    s.undo();
    EXPECT_EQ(s.current(), 0);
    s.undo();  // back to where go_to left
    EXPECT_EQ(s.current(), 2);
    EXPECT_NE(s.go_to(4), "");
    EXPECT_NE(s.go_to(-1), "");
}

TEST(Session, RefineModeChangesWeightsOnlyInSmallStepsThatStillShow) {
    Session s(12);
    s.select(0);
    s.set_evolution(with_add_node_always(s));
    s.new_generation();  // a parent with a hidden node
    Session plain = s;   // the same parent bred without refine, for comparison
    EvolutionSettings e = with_add_node_always(s);
    e.mutation.add_connection_prob = 1.0;
    e.mutation.activation_change_prob = 1.0;
    e.mutation.toggle_enable_prob = 1.0;
    e.refine = true;  // overrides every structural rate
    ASSERT_EQ(s.set_evolution(e), "");
    s.select(3);
    plain.select(3);
    const evo::EffectAsset parent = s.candidate(3);
    const neat::Genome& pg = parent.effect->genome;
    const evo::Descriptor pd = evo::describe(parent.effect);
    const double floor = evo::noise_floor(parent.effect);
    s.new_generation();
    plain.new_generation();
    std::vector<double> refined, ordinary;
    for (int k = 1; k < kCandidates; ++k) {
        const neat::Genome& g = s.candidate(k).effect->genome;
        ASSERT_EQ(g.nodes.size(), pg.nodes.size());
        ASSERT_EQ(g.connections.size(), pg.connections.size());
        EXPECT_EQ(g.hidden_activation, pg.hidden_activation);
        double largest = 0.0;
        for (size_t i = 0; i < g.connections.size(); ++i) {
            const auto &c = g.connections[i], &p = pg.connections[i];
            EXPECT_EQ(c.innovation, p.innovation);
            EXPECT_EQ(c.in, p.in);
            EXPECT_EQ(c.out, p.out);
            EXPECT_EQ(c.enabled, p.enabled);
            largest = std::max(largest, std::abs(c.weight - p.weight));
        }
        EXPECT_GT(largest, 0.0) << k;
        const double step = evo::descriptor_distance(evo::describe(s.candidate(k).effect), pd);
        EXPECT_GT(step, floor) << "offspring " << k << " cannot be told from its parent";
        refined.push_back(step);
        ordinary.push_back(evo::descriptor_distance(evo::describe(plain.candidate(k).effect), pd));
    }
    std::sort(refined.begin(), refined.end());
    std::sort(ordinary.begin(), ordinary.end());
    EXPECT_LT(refined[4], ordinary[4]);  // the median step is smaller
}

TEST(Session, StrengthZeroGivesClonesOfTheParent) {
    Session s(13);
    EvolutionSettings e = s.evolution();
    e.strength = 0.0;
    s.set_evolution(e);
    s.select(2);
    const uint64_t parent = neat::genome_hash(s.candidate(2).effect->genome);
    s.new_generation();
    for (const auto& c : s.candidates()) EXPECT_EQ(neat::genome_hash(c.effect->genome), parent);
}

TEST(Session, FixedSettingsApplyToAllNineAsOneUndoableEditAndToTheNextReset) {
    Session s(14);
    fx::EffectSettings st = s.settings();
    st.blend = fx::BlendMode::Alpha;
    st.texture = "spark.png";
    st.max_particles = 800;
    ASSERT_EQ(s.set_settings(st), "");
    ASSERT_EQ(s.generation_count(), 2);
    EXPECT_EQ(s.generation(1).origin, Origin::Edit);
    EXPECT_EQ(s.label(1), "Gen 0, edit 1: settings of all nine");
    for (const auto& c : s.candidates()) {
        EXPECT_EQ(c.effect->settings.blend, fx::BlendMode::Alpha);
        EXPECT_EQ(c.effect->settings.texture, "spark.png");
        EXPECT_EQ(c.effect->settings.max_particles, 800u);
    }
    ASSERT_EQ(s.undo(), "");  // one edit, one undo step: the settings it had
    EXPECT_EQ(s.candidate(4).effect->settings.blend, fx::BlendMode::Additive);
    EXPECT_EQ(s.settings().blend, fx::BlendMode::Additive);  // and the next reset's
    ASSERT_EQ(s.redo(), "");
    ASSERT_EQ(s.reset(), "");
    for (const auto& c : s.candidates()) EXPECT_EQ(c.effect->settings.texture, "spark.png");
}

TEST(Session, EditsFoldIntoTheGenerationTheyChangedAndAreNotCounted) {
    Session s(15);
    fx::EffectSettings st = s.settings();
    st.max_particles = 700;
    ASSERT_EQ(s.set_settings(st), "");  // 1: an edit of Gen 0
    st.max_particles = 600;
    ASSERT_EQ(s.set_settings(st), "");  // 2: a second edit in a row
    s.select(3);
    ASSERT_EQ(s.new_generation(), "");  // 3: bred from the edited nine
    ASSERT_EQ(s.go_to(0), "");
    s.select(1);
    ASSERT_EQ(s.new_generation(), "");  // 4: a branch from the unedited Gen 0
    const auto list = s.history_list();
    ASSERT_EQ(list.size(), 5u);
    EXPECT_EQ(list[1].label, "Gen 0, edit 1: settings of all nine");
    EXPECT_EQ(list[2].label, "Gen 0, edit 2: settings of all nine");
    EXPECT_EQ(list[3].label, "Gen 1 (from 0)");
    EXPECT_EQ(list[4].label, "Gen 2 (from 0)");
    const std::vector<int> numbers{list[0].number, list[1].number, list[2].number, list[3].number, list[4].number};
    EXPECT_EQ(numbers, (std::vector<int>{0, 0, 0, 1, 2}));
    const std::vector<int> nodes{list[0].node, list[1].node, list[2].node, list[3].node, list[4].node};
    EXPECT_EQ(nodes, (std::vector<int>{0, 0, 0, 3, 4}));
    EXPECT_EQ(list[2].edit, 2);
    EXPECT_EQ(list[3].edit, 0);
    EXPECT_TRUE(list[4].current);
}

TEST(Session, GenesAreEditedPerCandidateAndHistoryKeepsEachGenerationsSettings) {
    Session s(24);
    const evo::EffectAsset before2 = s.candidate(2), before3 = s.candidate(3);
    fx::EffectSettings st = s.candidate(2).effect->settings;
    st.shape = fx::Shape::Ring;
    st.ttl_min = 0.5f;
    st.ttl_max = std::max(st.ttl_max, 0.5f);
    st.input_age = !st.input_age;
    const int slots[] = {2};
    ASSERT_EQ(s.edit_candidates(slots, st, "shape of 3"), "");
    EXPECT_EQ(s.generation_count(), 2);
    EXPECT_EQ(s.candidate(2).effect->settings.shape, fx::Shape::Ring);
    EXPECT_EQ(s.candidate(2).effect->settings.input_age, st.input_age);
    EXPECT_EQ(s.candidate(2).effect->genome.num_inputs(), before2.effect->genome.num_inputs() + (st.input_age ? 1 : -1));
    EXPECT_EQ(fx::check_effect(s.candidate(2).effect.get()), "");
    EXPECT_EQ(s.candidate(3), before3);  // the others keep theirs
    EXPECT_EQ(s.caption(2).shape, "ring");
    s.undo();
    EXPECT_EQ(s.candidate(2), before2);
    s.go_to(1);
    EXPECT_EQ(s.candidate(2).effect->settings.shape, fx::Shape::Ring);
}

TEST(Session, OffspringInheritTheirParentsSettingsAndTheKeptParentIsThePick) {
    Session s(25);
    s.select(6);
    const evo::EffectAsset parent = s.candidate(6);
    fx::EffectSettings other = s.settings();
    other.blend = fx::BlendMode::Alpha;  // a later change of the next reset's settings...
    s.set_settings(other);
    s.undo();  // ... undone: the pick is as it was
    s.select(6);
    ASSERT_EQ(s.new_generation(), "");
    EXPECT_EQ(s.candidate(0), parent);
    for (int k = 1; k < kCandidates; ++k) {
        const fx::EffectSettings& c = s.candidate(k).effect->settings;
        EXPECT_EQ(c.max_particles, parent.effect->settings.max_particles);
        EXPECT_EQ(c.blend, parent.effect->settings.blend);
        // A reset immigrant may have the fresh candidate's genes; the designer-fixed ones stay.
        if (s.candidate(k).lineage.parents.size() == 2) continue;
        // Genes mutate with small probabilities: most of each child's are its parent's.
        int genes = 0, same = 0;
        for (const fx::SettingField& f : fx::settings_schema()) {
            if (!evo::is_gene(f) || f.type == fx::FieldType::Text) continue;
            ++genes;
            same += fx::field_value(c, f) == fx::field_value(parent.effect->settings, f);
        }
        EXPECT_GE(2 * same, genes) << "offspring " << k << " kept " << same << " of " << genes << " genes";
    }
}

TEST(Session, AResetDrawsEachCandidatesOwnGenes) {
    Session s(26);
    std::set<int> shapes;
    std::set<float> sizes;
    for (const auto& c : s.candidates()) {
        shapes.insert(static_cast<int>(c.effect->settings.shape));
        sizes.insert(c.effect->settings.particle_size);
    }
    EXPECT_GE(shapes.size(), 3u);
    EXPECT_EQ(sizes.size(), 9u);
}

TEST(Session, MisuseReturnsAMessageAndChangesNothing) {
    Session s(15);
    EXPECT_NE(s.select(9), "");
    EXPECT_NE(s.select(-1), "");
    EXPECT_NE(s.toggle_select(9), "");
    EXPECT_NE(s.go_to(3), "");
    fx::EffectSettings st = s.settings();
    st.ttl_max = -1.0f;
    EXPECT_EQ(s.set_settings(st).rfind("settings.ttl", 0), 0u) << s.set_settings(st);
    EvolutionSettings e = s.evolution();
    e.mutation.add_node_prob = 2.0;
    EXPECT_EQ(s.set_evolution(e), "evolution.add_node_prob: must be a probability in [0, 1]");
    e = {};
    e.strength = std::nan("");
    EXPECT_NE(s.set_evolution(e), "");
    EXPECT_NE(s.set_class(static_cast<fx::EffectClass>(9)), "");
    EXPECT_NE(s.save_candidate(12, "/tmp/x.neatfx"), "");
    EXPECT_NE(s.open_effect("/nonexistent/dir/none.neatfx"), "");
    EXPECT_EQ(s.revision(), 0u);
    EXPECT_EQ(s.generation_count(), 1);
}

TEST(Session, OpenEffectSeedsARootWithTheFileAndEightOffspring) {
    const auto dir = testing::temp_dir("open");
    Session other(16, fx::EffectClass::Beam);
    evo::BreedSettings strong;
    strong.strength = 8.0;
    evo::EffectAsset file = evo::mutate(other.candidate(0), strong, 3);
    for (int r = 0; r < 6; ++r) file = evo::mutate(file, strong, 100 + static_cast<uint64_t>(r));
    file.metadata.name = "fire";
    fx::Effect edited = file.effect.edit();
    edited.settings.emission_rate = 77.0f;
    file.effect = fx::CheckedEffect::check_or_throw(edited);
    io::save_effect(dir / "fire.neatfx", file);

    Session s(17, fx::EffectClass::Generic);
    ASSERT_EQ(s.open_effect(dir / "fire.neatfx"), "");
    EXPECT_EQ(s.current(), 1);
    EXPECT_EQ(s.generation(1).origin, Origin::Seed);
    EXPECT_EQ(s.generation(1).parent, -1);
    EXPECT_EQ(s.label(1), "Gen 1 (opened fire.neatfx)");
    EXPECT_EQ(s.cls(), fx::EffectClass::Beam);
    EXPECT_EQ(s.settings().emission_rate, 77.0f);
    EXPECT_EQ(io::effect_to_json(s.candidate(0)), io::effect_to_json(file));
    for (int k = 1; k < kCandidates; ++k) {
        const auto& parents = s.candidate(k).lineage.parents;  // a mutant's, or an immigrant's two
        EXPECT_EQ(std::count(parents.begin(), parents.end(), file.lineage.id), 1);
        EXPECT_LE(parents.size(), 2u);
        EXPECT_EQ(fx::check_effect(s.candidate(k).effect.get()), "");
    }
    // An effect a file cannot hold is refused with a message.
    evo::EffectAsset bad = file;
    bad.lineage.id = "not an id!";
    EXPECT_EQ(s.load_effect_as_seed(bad).rfind("cannot open this effect: ", 0), 0u);
    EXPECT_EQ(s.generation_count(), 2);
    // Save effect writes the chosen candidate.
    ASSERT_EQ(s.save_candidate(4, dir / "out.neatfx", "my beam"), "");
    const evo::EffectAsset saved = io::load_effect(dir / "out.neatfx");
    EXPECT_EQ(saved.metadata.name, "my beam");
    EXPECT_EQ(saved.lineage.id, s.candidate(4).lineage.id);
    EXPECT_NE(s.save_candidate(4, dir / "no" / "such" / "dir.neatfx"), "");
    std::filesystem::remove_all(dir);
}

TEST(Session, CaptionsNameEachCandidatesOwnActivationShapeAndInputs) {
    const Session s(18, fx::EffectClass::Plane);
    std::set<std::string> texts;
    for (int k = 0; k < kCandidates; ++k) {
        const Caption c = s.caption(k);
        const fx::Effect& e = s.candidate(k).effect.get();
        EXPECT_EQ(c.activation, neat::activation_name(e.genome.hidden_activation));
        EXPECT_EQ(c.shape, fx::shape_name(e.settings.shape));
        std::string inputs;
        for (const auto& n : fx::effect_layout(e).input_names()) inputs += (inputs.empty() ? "" : " ") + n;
        EXPECT_EQ(c.inputs, inputs);
        EXPECT_EQ(c.structure, "0 hidden, " + std::to_string(e.genome.num_enabled_connections()) + " connections");
        EXPECT_EQ(c.text(), c.activation + " | " + c.shape + " | " + c.inputs);
        texts.insert(c.text());
    }
    EXPECT_GE(texts.size(), 5u);  // the nine differ in kind, and their captions say so
}

TEST(Session, EveryChangeBumpsTheRevisionAndMarkSavedClearsDirty) {
    Session s(19);
    EXPECT_FALSE(s.dirty());
    s.select(1);
    EXPECT_TRUE(s.dirty());
    const uint64_t r = s.revision();
    s.mark_saved();
    EXPECT_FALSE(s.dirty());
    s.new_generation();
    EXPECT_GT(s.revision(), r);
    EXPECT_TRUE(s.dirty());
    s.mark_saved();
    s.clear_selection();  // nothing selected: no change
    s.go_to(s.current());
    EXPECT_FALSE(s.dirty());
    s.select(2);
    s.mark_saved();
    s.select(2);  // already the selection: no change
    EXPECT_FALSE(s.dirty());
}

TEST(Session, TheSameSeedAndActionsGiveTheSameSessionAndAnotherSeedAnother) {
    Session a(20), b(20), c(21);
    testing::run_script(a);
    testing::run_script(b);
    testing::run_script(c);
    EXPECT_EQ(session_to_text(a), session_to_text(b));
    EXPECT_NE(session_to_text(a), session_to_text(c));
    EXPECT_EQ(a.generation_count(), 6);
    EXPECT_EQ(a.current(), 5);
}

}  // namespace
}  // namespace neatfx::iec
