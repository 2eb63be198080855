// Breeding operators on effect files: mutate and cross (io/effect_ops.h).
#include <gtest/gtest.h>

#include <string>

#include "effect_test_util.h"
#include "io/effect_ops.h"

namespace neatfx::io {
namespace {

using testing::sample_effect;

std::string error_of_cross(const EffectFile& a, const EffectFile& b) {
    try {
        (void)cross_effects(a, b, 1);
    } catch (const EffectFileError& e) {
        return e.what();
    }
    return "";
}

TEST(EffectOps, MutateGivesAValidChildWithTheParentAsLineage) {
    const EffectFile parent = sample_effect(fx::EffectClass::Beam, 1);
    for (uint64_t seed = 0; seed < 20; ++seed) {
        const EffectFile child = mutate_effect(parent, seed, 3.0);
        EXPECT_EQ(fx::check_effect(child.effect), "");
        EXPECT_EQ(child.lineage.parents, std::vector<std::string>{parent.lineage.id});
        EXPECT_EQ(child.lineage.generation, parent.lineage.generation + 1);
        EXPECT_EQ(child.lineage.id.size(), 16u);
        EXPECT_NE(child.lineage.id, parent.lineage.id);
        EXPECT_EQ(child.effect.cls, parent.effect.cls);
        EXPECT_EQ(child.metadata.name, parent.metadata.name);
        EXPECT_EQ(effect_to_text(effect_from_text(effect_to_text(child))), effect_to_text(child));
    }
}

TEST(EffectOps, MutateIsDeterministicForASeedAndVariesAcrossSeeds) {
    const EffectFile parent = sample_effect(fx::EffectClass::Generic, 2);
    EXPECT_EQ(effect_to_text(mutate_effect(parent, 5)), effect_to_text(mutate_effect(parent, 5)));
    EXPECT_NE(effect_to_text(mutate_effect(parent, 5)), effect_to_text(mutate_effect(parent, 6)));
}

TEST(EffectOps, MutateStrengthZeroKeepsTheGenomeAndStrongMutationGrowsIt) {
    const EffectFile parent = sample_effect(fx::EffectClass::Trail, 3);
    EXPECT_EQ(neat::genome_hash(mutate_effect(parent, 9, 0.0).effect.genome),
              neat::genome_hash(parent.effect.genome));
    EffectFile f = parent;
    for (uint64_t s = 0; s < 30; ++s) f = mutate_effect(f, s, 10.0);
    EXPECT_GT(f.effect.genome.num_hidden(), parent.effect.genome.num_hidden());
    EXPECT_EQ(f.lineage.generation, parent.lineage.generation + 30);
    EXPECT_THROW((void)mutate_effect(parent, 1, -1.0), EffectFileError);
    EXPECT_THROW((void)mutate_effect(parent, 1, std::nan("")), EffectFileError);
}

TEST(EffectOps, MutateNumbersNewInnovationsAboveTheParents) {
    const EffectFile parent = sample_effect(fx::EffectClass::Plane, 4);
    uint32_t max_parent = 0;
    for (const auto& c : parent.effect.genome.connections) max_parent = std::max(max_parent, c.innovation);
    for (uint64_t seed = 0; seed < 10; ++seed) {
        const EffectFile child = mutate_effect(parent, seed, 10.0);
        for (const auto& c : child.effect.genome.connections)
            if (parent.effect.genome.connection_index(c.innovation) < 0) {
                EXPECT_GT(c.innovation, max_parent);
            }
    }
}

TEST(EffectOps, CrossGivesAValidChildOfBothParents) {
    const EffectFile a = sample_effect(fx::EffectClass::Generic, 5);
    EffectFile b = mutate_effect(a, 77, 5.0);
    b.lineage.generation = 9;
    const EffectFile child = cross_effects(a, b, 3);
    EXPECT_EQ(fx::check_effect(child.effect), "");
    EXPECT_EQ(child.lineage.parents, (std::vector<std::string>{a.lineage.id, b.lineage.id}));
    EXPECT_EQ(child.lineage.generation, 10u);
    EXPECT_EQ(effect_to_text(cross_effects(a, b, 3)), effect_to_text(child));
}

TEST(EffectOps, CrossRefusesDifferentClassesAndLayouts) {
    const EffectFile beam = sample_effect(fx::EffectClass::Beam, 6);
    const EffectFile plane = sample_effect(fx::EffectClass::Plane, 6);
    EXPECT_NE(error_of_cross(beam, plane).find("cross: a is beam, b is plane"), std::string::npos)
        << error_of_cross(beam, plane);
    const EffectFile wide = sample_effect(fx::EffectClass::Beam, 7, 2, /*options=*/true);
    EXPECT_NE(error_of_cross(beam, wide).find("cross: the network layouts differ"), std::string::npos)
        << error_of_cross(beam, wide);
}

}  // namespace
}  // namespace neatfx::io
