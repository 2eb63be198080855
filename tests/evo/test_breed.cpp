// The breeding operators (evo/breed.h): mutate, cross, blend and offspring, as the editor, the CLI and
// the C API all use them.
#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <set>
#include <string>

#include "evo/breed.h"
#include "evo/genes.h"
#include "evo/reset.h"
#include "fx/settings_schema.h"
#include "neat/genome.h"
#include "tests/evo/sample_assets.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::evo {
namespace {

using testing::sample_effect;

BreedSettings at_strength(double s) {
    BreedSettings b;
    b.strength = s;
    return b;
}

std::string error_of_cross(const EffectAsset& a, const EffectAsset& b) {
    try {
        (void)cross(a, b, 1);
    } catch (const BreedError& e) {
        return e.what();
    }
    return "";
}

/// A random effect with lineage, as a reset makes one.
EffectAsset fresh(fx::EffectClass cls, uint64_t seed) {
    Rng rng(seed);
    EffectAsset f;
    f.effect = neatfx::fixtures::minimal_effect(cls, rng);
    f.lineage.id = new_effect_id(rng);
    return f;
}

TEST(Breed, MutateGivesAValidChildWithTheParentAsLineage) {
    const EffectAsset parent = sample_effect(fx::EffectClass::Beam, 1);
    for (uint64_t seed = 0; seed < 20; ++seed) {
        const EffectAsset child = mutate(parent, at_strength(3.0), seed);
        EXPECT_EQ(fx::check_effect(child.effect.get()), "");
        EXPECT_EQ(child.lineage.parents, std::vector<std::string>{parent.lineage.id});
        EXPECT_EQ(child.lineage.generation, parent.lineage.generation + 1);
        EXPECT_EQ(child.lineage.id.size(), 16u);
        EXPECT_NE(child.lineage.id, parent.lineage.id);
        EXPECT_EQ(child.effect->cls, parent.effect->cls);
        EXPECT_EQ(child.metadata.name, parent.metadata.name);
    }
}

TEST(Breed, MutateIsDeterministicForASeedAndVariesAcrossSeeds) {
    const EffectAsset parent = sample_effect(fx::EffectClass::Generic, 2);
    EXPECT_EQ(mutate(parent, {}, 5), mutate(parent, {}, 5));
    EXPECT_NE(mutate(parent, {}, 5).effect, mutate(parent, {}, 6).effect);
}

TEST(Breed, AMutationThatChangedNothingIsRetriedSoNoChildIsACopy) {
    // The 2002 rates alone leave about one child in five unchanged; nine slots cannot afford it.
    int copies = 0;
    for (uint64_t seed = 0; seed < 400; ++seed) {
        const EffectAsset parent = fresh(fx::EffectClass::Generic, seed);
        if (mutate(parent, {}, seed * 7 + 1).effect == parent.effect) ++copies;
    }
    EXPECT_EQ(copies, 0);
}

TEST(Breed, StrengthScalesTheWeightStepAndTheStructuralRates) {
    // Mean |weight change| per child and the share of children that grow, at 0.1 and at 1 (with
    // the paper's ports, so no input-set gene adds or drops connections).
    auto measure = [](double strength, double* step, double* grown) {
        double dw = 0.0;
        int n = 0, grew = 0;
        BreedSettings b = at_strength(strength);
        b.paper_layouts = true;
        for (uint64_t seed = 0; seed < 300; ++seed) {
            const EffectAsset parent = fresh(fx::EffectClass::Generic, seed);
            const EffectAsset child = mutate(parent, b, seed + 1000);
            const auto& pc = parent.effect->genome.connections;
            const auto& cc = child.effect->genome.connections;
            if (cc.size() != pc.size()) ++grew;
            for (const auto& c : pc) {
                const int k = child.effect->genome.connection_index(c.innovation);
                ASSERT_GE(k, 0) << "seed " << seed << ": a mutation dropped a connection";
                dw += std::fabs(cc[static_cast<size_t>(k)].weight - c.weight);
                ++n;
            }
        }
        *step = dw / n;
        *grown = grew / 300.0;
    };
    double small_step, small_grown, full_step, full_grown;
    measure(0.1, &small_step, &small_grown);
    measure(1.0, &full_step, &full_grown);
    EXPECT_LT(small_step, 0.25 * full_step) << small_step << " vs " << full_step;
    EXPECT_LT(small_grown, 0.5 * full_grown) << small_grown << " vs " << full_grown;
    EXPECT_GT(full_grown, 0.05);  // add node 0.1 (a minimal genome has no pair left to connect)
}

TEST(Breed, StrengthZeroClonesTheGenomeAndStrongMutationGrowsIt) {
    const EffectAsset parent = sample_effect(fx::EffectClass::Trail, 3);
    EXPECT_EQ(mutate(parent, at_strength(0.0), 9).effect, parent.effect);
    EffectAsset f = parent;
    for (uint64_t s = 0; s < 30; ++s) f = mutate(f, at_strength(10.0), s);
    EXPECT_GT(f.effect->genome.num_hidden(), parent.effect->genome.num_hidden());
    EXPECT_EQ(f.lineage.generation, parent.lineage.generation + 30);
    EXPECT_THROW((void)mutate(parent, at_strength(-1.0), 1), BreedError);
    EXPECT_THROW((void)mutate(parent, at_strength(std::nan("")), 1), BreedError);
}

TEST(Breed, CrossGivesAValidChildOfBothParents) {
    const EffectAsset a = sample_effect(fx::EffectClass::Generic, 5);
    EffectAsset b = mutate(a, at_strength(5.0), 77);
    b.lineage.generation = 9;
    const EffectAsset child = cross(a, b, 3);
    EXPECT_EQ(fx::check_effect(child.effect.get()), "");
    EXPECT_EQ(child.lineage.parents, (std::vector<std::string>{a.lineage.id, b.lineage.id}));
    EXPECT_EQ(child.lineage.generation, 10u);
    EXPECT_EQ(cross(a, b, 3), child);
}

TEST(Breed, CrossRefusesDifferentClassesButCrossesDifferentInputSets) {
    const EffectAsset beam = sample_effect(fx::EffectClass::Beam, 6);
    const EffectAsset plane = sample_effect(fx::EffectClass::Plane, 6);
    EXPECT_NE(error_of_cross(beam, plane).find("cross: a is beam, b is plane"), std::string::npos)
        << error_of_cross(beam, plane);
    // A wider layout (Age, T, A on) crossed with the paper's: the child has a's layout, and the
    // genes between the ports both have come from either parent, aligned.
    const EffectAsset wide = sample_effect(fx::EffectClass::Beam, 7, 2, /*options=*/true);
    for (const auto& [a, b] : {std::pair{&beam, &wide}, std::pair{&wide, &beam}}) {
        const EffectAsset child = cross(*a, *b, 3);
        EXPECT_EQ(fx::check_effect(child.effect.get()), "");
        EXPECT_EQ(fx::effect_layout(child.effect.get()).inputs, fx::effect_layout(a->effect.get()).inputs);
        EXPECT_EQ(child.effect->settings, a->effect->settings);
    }
}

TEST(Breed, OffspringOfSeveralParentsCrossesTwoDistinctOnesThenMutates) {
    std::vector<EffectAsset> parents;
    for (uint64_t s = 0; s < 3; ++s) parents.push_back(sample_effect(fx::EffectClass::Generic, 20 + s));
    for (uint64_t seed = 0; seed < 30; ++seed) {
        const EffectAsset child = offspring(parents, {}, seed);
        ASSERT_EQ(child.lineage.parents.size(), 2u);
        EXPECT_NE(child.lineage.parents[0], child.lineage.parents[1]);
        EXPECT_EQ(fx::check_effect(child.effect.get()), "");
    }
    // One parent: exactly mutate().
    EXPECT_EQ(offspring(std::span<const EffectAsset>(parents.data(), 1), {}, 4), mutate(parents[0], {}, 4));
}

/// `base` with the emission pattern `bursts` (a stream of 200/s, or 300 every 1.5 s).
EffectAsset with_pattern(const EffectAsset& base, bool bursts) {
    fx::Effect e = base.effect.edit();
    e.settings.burst_count = bursts ? 300 : 0;
    e.settings.burst_interval = bursts ? 1.5f : 0.0f;
    e.settings.emission_rate = bursts ? 0.0f : 200.0f;
    EffectAsset out = base;
    out.effect = fx::CheckedEffect::check_or_throw(std::move(e));
    return out;
}

// No frozen trait: for every gene row of the schema table that a class uses, and for the output
// activation, some mutant of a fixed parent changes it, and every mutant stays valid. The rows of
// the emission pattern are checked among the mutants that kept the parent's pattern (a stream's
// rate, bursts' size and interval), so a row with rate 0 fails here, and the pattern switches too.
TEST(Breed, EveryGeneOfTheSchemaAndTheOutputActivationMutate) {
    constexpr int kChildren = 1000;
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        Rng rng(70 + static_cast<uint64_t>(c));
        const EffectAsset base = reset_candidates(cls, fx::default_settings(cls), {}, 1, rng)[0];
        const bool has_pattern = fx::find_setting("burst_count")->applies_to(cls);
        std::set<std::string_view> changed;
        int switched = 0, output_changed = 0;
        for (const bool bursts : {false, true}) {
            if (bursts && !has_pattern) continue;
            const EffectAsset parent = has_pattern ? with_pattern(base, bursts) : base;
            const fx::EffectSettings& ps = parent.effect->settings;
            for (int k = 0; k < kChildren; ++k) {
                const EffectAsset child = mutate(parent, {}, 1000 * static_cast<uint64_t>(c) + static_cast<uint64_t>(k));
                const fx::Effect& e = child.effect.get();
                ASSERT_EQ(fx::check_effect(e), "");
                ASSERT_EQ(neat::check_genome(e.genome, /*feed_forward=*/true), "");
                output_changed += e.genome.output_activation != parent.effect->genome.output_activation;
                const bool same_pattern = (e.settings.burst_count > 0) == bursts;
                switched += !same_pattern;
                for (const fx::SettingField& f : fx::settings_schema()) {
                    if (f.type == fx::FieldType::Text) continue;
                    const double v = fx::field_value(e.settings, f);
                    ASSERT_TRUE(std::isfinite(v)) << f.key;
                    ASSERT_GE(v, f.lo) << f.key;
                    ASSERT_LE(v, f.hi) << f.key;
                    if (!f.gene.gene) {
                        EXPECT_EQ(v, fx::field_value(ps, f)) << f.key << " is designer-fixed";
                    } else if (same_pattern && v != fx::field_value(ps, f)) {
                        changed.insert(f.key);
                    }
                }
                if (e.settings.emission_rate == 0.0f && has_pattern) {
                    ASSERT_GE(e.settings.burst_count, 1u);
                }
            }
        }
        for (const fx::SettingField& f : fx::settings_schema()) {
            if (f.gene.gene && f.applies_to(cls)) {
                EXPECT_TRUE(changed.count(f.key)) << fx::class_name(cls) << ": gene " << f.key << " never mutated";
            }
        }
        EXPECT_GT(output_changed, 0) << fx::class_name(cls) << ": the output activation never mutated";
        if (has_pattern) {
            EXPECT_GT(switched, 0) << fx::class_name(cls) << ": stream and bursts never switched";
        }
    }
}

TEST(Breed, RefineKeepsTheOutputActivationAndTheSettings) {
    const EffectAsset parent = sample_effect(fx::EffectClass::Generic, 5);
    BreedSettings b;
    b.refine = true;
    for (uint64_t seed = 1; seed <= 50; ++seed) {
        const EffectAsset child = mutate(parent, b, seed);
        EXPECT_EQ(child.effect->genome.output_activation, parent.effect->genome.output_activation);
        EXPECT_EQ(child.effect->settings, parent.effect->settings);
    }
}

/// Two effects of one lineage that differ in weights, structure and settings: a and a child of it
/// mutated hard a few times.
std::pair<EffectAsset, EffectAsset> related_pair(fx::EffectClass cls, uint64_t seed) {
    const EffectAsset a = sample_effect(cls, seed);
    EffectAsset b = a;
    for (uint64_t k = 1; k <= 4; ++k) b = mutate(b, at_strength(3.0), seed * 100 + k);
    return {a, b};
}

TEST(Breed, BlendEndsAreItsTwoEffectsExactly) {
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto [a, b] = related_pair(static_cast<fx::EffectClass>(c), 11 + static_cast<uint64_t>(c));
        ASSERT_NE(a.effect.get(), b.effect.get());
        EXPECT_EQ(blend(a, b, 0.0, 1).effect.get(), a.effect.get());
        EXPECT_EQ(blend(a, b, 1.0, 1).effect.get(), b.effect.get());
        const EffectAsset mid = blend(a, b, 0.5, 1);
        EXPECT_EQ(mid.lineage.parents, (std::vector<std::string>{a.lineage.id, b.lineage.id}));
        EXPECT_NE(mid.lineage.id, a.lineage.id);
        EXPECT_NE(mid.effect.get(), a.effect.get());
        EXPECT_NE(mid.effect.get(), b.effect.get());
    }
}

TEST(Breed, BlendInterpolatesSharedWeightsAndNumbersOnTheNearerTopology) {
    const auto [a, b] = related_pair(fx::EffectClass::Generic, 5);
    const neat::Genome& ga = a.effect->genome;
    const neat::Genome& gb = b.effect->genome;
    const EffectAsset q = blend(a, b, 0.25, 7);
    const neat::Genome& gq = q.effect->genome;
    ASSERT_EQ(gq.connections.size(), ga.connections.size());  // a's topology, a quarter of the way
    EXPECT_EQ(gq.nodes, ga.nodes);
    int shared = 0;
    for (size_t i = 0; i < gq.connections.size(); ++i) {
        const neat::ConnectionGene& c = gq.connections[i];
        ASSERT_EQ(c.innovation, ga.connections[i].innovation);
        const int ib = gb.connection_index(c.innovation);
        const double wa = ga.connections[i].weight;
        if (ib < 0) {
            EXPECT_EQ(c.weight, wa);
            continue;
        }
        ++shared;
        EXPECT_NEAR(c.weight, 0.75 * wa + 0.25 * gb.connections[static_cast<size_t>(ib)].weight, 1e-12);
    }
    EXPECT_GT(shared, 0);
    int between = 0;
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (!f.gene.gene || f.type != fx::FieldType::Number || !f.applies_to(fx::EffectClass::Generic)) continue;
        const double va = fx::field_value(a.effect->settings, f), vb = fx::field_value(b.effect->settings, f);
        const double vq = fx::field_value(q.effect->settings, f);
        if (evo::in_emission_pattern(f) && (a.effect->settings.burst_count == 0) != (b.effect->settings.burst_count == 0))
            continue;
        EXPECT_GE(vq, std::min(va, vb) - 1e-6) << f.key;
        EXPECT_LE(vq, std::max(va, vb) + 1e-6) << f.key;
        between += va != vb;
    }
    EXPECT_GT(between, 0) << "the pair should differ in some number";
    EXPECT_EQ(blend(a, b, 0.75, 7).effect->genome.connections.size(), gb.connections.size());  // b's from 0.5 on
}

TEST(Breed, BlendOfThreeGivesEachAtItsCornerAndTheWeightedMeanBetween) {
    const auto [a, b] = related_pair(fx::EffectClass::Generic, 8);
    EffectAsset c = a;
    for (uint64_t k = 1; k <= 3; ++k) c = mutate(c, at_strength(3.0), 900 + k);
    const EffectAsset* parts[] = {&a, &b, &c};
    for (size_t corner = 0; corner < 3; ++corner) {
        double w[3] = {0.0, 0.0, 0.0};
        w[corner] = 1.0;
        EXPECT_EQ(blend(parts, w, 3).effect.get(), parts[corner]->effect.get()) << corner;
    }
    const double w[] = {0.5, 0.2, 0.3};  // a's topology (its weight is the largest)
    const EffectAsset q = blend(parts, w, 3);
    EXPECT_EQ(q.lineage.parents, (std::vector<std::string>{a.lineage.id, b.lineage.id, c.lineage.id}));
    const neat::Genome& gq = q.effect->genome;
    ASSERT_EQ(gq.nodes, a.effect->genome.nodes);
    int all_three = 0;
    for (const neat::ConnectionGene& g : gq.connections) {
        double sum = 0.0, of = 0.0;
        int having = 0;
        for (size_t i = 0; i < 3; ++i) {
            const neat::Genome& pg = parts[i]->effect->genome;
            if (const int k = pg.connection_index(g.innovation); k >= 0)
                sum += w[i] * pg.connections[static_cast<size_t>(k)].weight, of += w[i], ++having;
        }
        EXPECT_NEAR(g.weight, sum / of, 1e-12);
        all_three += having == 3;
    }
    EXPECT_GT(all_three, 0);
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (!f.gene.gene || f.type != fx::FieldType::Number || !f.applies_to(fx::EffectClass::Generic) ||
            evo::in_emission_pattern(f))
            continue;
        double lo = 1e300, hi = -1e300;
        for (const EffectAsset* p : parts) lo = std::min(lo, fx::field_value(p->effect->settings, f)), hi = std::max(hi, fx::field_value(p->effect->settings, f));
        const double v = fx::field_value(q.effect->settings, f);
        EXPECT_GE(v, lo - 1e-6) << f.key;
        EXPECT_LE(v, hi + 1e-6) << f.key;
    }
}

TEST(Breed, BlendRefusesWeightsThatAreNotConvex) {
    const EffectAsset a = sample_effect(fx::EffectClass::Trail, 4), b = sample_effect(fx::EffectClass::Trail, 5);
    const EffectAsset* parts[] = {&a, &b};
    for (const auto& w : std::vector<std::array<double, 2>>{{0.7, 0.7}, {-0.5, 1.5}, {std::nan(""), 1.0}, {0.2, 0.2}})
        EXPECT_THROW((void)blend(parts, w, 1), BreedError) << w[0] << ", " << w[1];
    const double one[] = {1.0};
    EXPECT_THROW((void)blend(parts, one, 1), BreedError) << "one weight for two effects";
}

TEST(Breed, BlendRefusesAnotherClassAndASharePastTheEnds) {
    const EffectAsset beam = sample_effect(fx::EffectClass::Beam, 1), plane = sample_effect(fx::EffectClass::Plane, 2);
    EXPECT_THROW((void)blend(beam, plane, 0.5, 1), BreedError);
    for (double t : {-0.1, 1.5, std::nan("")}) EXPECT_THROW((void)blend(beam, beam, t, 1), BreedError) << t;
}

}  // namespace
}  // namespace neatfx::evo
