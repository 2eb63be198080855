// The behaviour descriptor and the motion-kind classifier (evo/descriptor.h), on the frozen
// benchmark targets (bench/targets/), hand-wired effects whose motion is known.
#include <gtest/gtest.h>

#include <string>

#include "evo/descriptor.h"
#include "evo/variation.h"
#include "io/effect_file.h"

namespace neatfx::evo {
namespace {

fx::CheckedEffect target(const std::string& name) {
    return io::load_effect(std::string(NEATFX_SOURCE_DIR) + "/bench/targets/" + name + ".neatfx").effect;
}

TEST(Descriptor, IsDeterministicAndZeroFromItself) {
    const fx::CheckedEffect e = target("vortex");
    const Descriptor a = describe(e), b = describe(e);
    EXPECT_EQ(descriptor_distance(a, b), 0.0);
    EXPECT_TRUE(a.finite);
    DescriptorOptions other;
    other.seed = 7;
    EXPECT_GT(descriptor_distance(a, describe(e, other)), 0.0);  // another seed is another run
}

TEST(Descriptor, ClassifiesTheTargetsByTheirMotion) {
    EXPECT_EQ(classify(describe(target("vortex"))), MotionKind::Swirl);
    EXPECT_EQ(classify(describe(target("spiral"))), MotionKind::Swirl);
    EXPECT_EQ(classify(describe(target("burst"))), MotionKind::Burst);
    EXPECT_EQ(classify(describe(target("fountain"))), MotionKind::Fountain);
    EXPECT_EQ(classify(describe(target("campfire"))), MotionKind::Jet);
}

TEST(Descriptor, MeasuresWhatTheTargetsDo) {
    const Descriptor vortex = describe(target("vortex"));
    const Descriptor burst = describe(target("burst"));
    const Descriptor fountain = describe(target("fountain"));
    EXPECT_GT(vortex.at.back().swirl, 0.8f);  // moving round the vertical axis
    EXPECT_GT(burst.at.back().radial, 0.9f);  // straight out from the centre
    EXPECT_GT(fountain.rise_young, 1.0f);     // up while young...
    EXPECT_LT(fountain.rise_old, -1.0f);      // ...and falling back when old
}

TEST(Descriptor, DifferentEffectsAreFartherApartThanAnEffectFromItselfWithAnotherSeed) {
    const char* names[] = {"vortex", "burst", "fountain", "campfire", "rain", "spiral"};
    for (const char* a : names) {
        const double floor = noise_floor(target(a));
        EXPECT_GT(floor, 0.0) << a;
        for (const char* b : names) {
            if (std::string(a) == b) continue;
            EXPECT_GT(descriptor_distance(describe(target(a)), describe(target(b))), 2.0 * floor) << a << " vs " << b;
        }
    }
}

TEST(Descriptor, NoTargetIsADud) {
    for (const char* name : {"vortex", "burst", "fountain", "campfire", "rain", "spiral", "ripple", "lightning"})
        EXPECT_STREQ(dud_reason(describe(target(name))), "") << name;
}

}  // namespace
}  // namespace neatfx::evo
