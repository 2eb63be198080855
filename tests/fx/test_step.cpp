// Stepping, for every class: time to live respected, emission rate and cap, no NaN from
// exploding genomes, same-seed determinism (state hash), frame-rate independence, thread-count
// independence (one system split over threads, and nine systems in parallel), prefill.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "fx_test_util.h"
#include "net/batched.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx {
namespace {

using testing::kAllClasses;

EffectSettings busy_settings(EffectClass cls) {
    EffectSettings s = default_settings(cls);
    s.max_particles = 3000;
    s.emission_rate = 800.0f;
    s.ttl_min = 0.3f;
    s.ttl_max = 1.2f;
    s.beams_per_system = 40;
    s.trail_length = 8;
    s.input_age = true;  // exercise the options too
    s.input_random = true;
    s.input_time = true;
    s.output_size = true;
    s.output_alpha = true;
    return s;
}

Effect busy_effect(EffectClass cls, neat::Activation act, uint64_t seed) {
    EffectSettings s = busy_settings(cls);
    Rng rng(seed);
    Effect e = neatfx::fixtures::minimal_effect(cls, rng, act).edit();
    e.settings = s;
    e.genome = neat::minimal_genome(effect_layout(e).minimal(), act, neat::Activation::Identity, 1.0, rng);
    neat::MutationSettings ms;
    ms.add_node_prob = 0.5;
    ms.add_connection_prob = 0.6;
    ms.feed_forward = false;
    for (int g = 0; g < 30; ++g) neat::mutate(e.genome, ms, rng);
    e.genome.hidden_activation = act;
    return e;
}

TEST(Step, TimeToLiveIsRespected) {
    for (EffectClass cls : kAllClasses) {
        const Effect e = busy_effect(cls, neat::Activation::Sine, 1);
        System sys(testing::checked(e), 1);
        for (int step = 0; step < 300; ++step) {
            sys.step_fixed();
            for (size_t o = 0; o < sys.count(); ++o) {
                ASSERT_LT(sys.ages()[o], sys.ttls()[o]) << class_name(cls) << " step " << step;
                ASSERT_GE(sys.ttls()[o], e.settings.ttl_min);
                ASSERT_LE(sys.ttls()[o], e.settings.ttl_max);
            }
        }
    }
}

TEST(Step, EmissionRateIsHonoured) {
    for (EffectClass cls : {EffectClass::Generic, EffectClass::Plane, EffectClass::Trail}) {
        Effect e = busy_effect(cls, neat::Activation::Tanh, 2);
        e.settings.ttl_min = e.settings.ttl_max = 5.0f;
        e.settings.emission_rate = 333.0f;
        System sys(testing::checked(e), 2);
        for (int i = 0; i < 60; ++i) sys.step_fixed();  // 1 s
        EXPECT_NEAR(double(sys.count()), 333.0, 1.0) << class_name(cls);
        for (int i = 0; i < 60; ++i) sys.step_fixed();
        EXPECT_NEAR(double(sys.count()), 666.0, 1.0) << class_name(cls);
    }
}

TEST(Step, EmissionIsCappedByMaxParticles) {
    Effect e = busy_effect(EffectClass::Generic, neat::Activation::Tanh, 3);
    e.settings.ttl_min = e.settings.ttl_max = 5.0f;
    e.settings.emission_rate = 5000.0f;
    e.settings.max_particles = 1000;
    System sys(testing::checked(e), 3);
    for (int i = 0; i < 60; ++i) sys.step_fixed();
    EXPECT_EQ(sys.count(), 1000u);
    EXPECT_EQ(sys.capacity(), 1000u);
}

TEST(Step, BurstsAtStartAndEveryInterval) {
    Effect e = busy_effect(EffectClass::Generic, neat::Activation::Tanh, 4);
    e.settings.ttl_min = e.settings.ttl_max = 10.0f;
    e.settings.emission_rate = 0.0f;
    e.settings.burst_count = 100;
    System sys(testing::checked(e), 4);
    sys.step_fixed();
    EXPECT_EQ(sys.count(), 100u);
    for (int i = 0; i < 59; ++i) sys.step_fixed();
    EXPECT_EQ(sys.count(), 100u);  // one burst only
    e.settings.burst_interval = 0.5f;
    System again(testing::checked(e), 4);
    for (int i = 0; i < 60; ++i) again.step_fixed();  // bursts at 0 and 0.5 s
    EXPECT_EQ(again.count(), 200u);
}

TEST(Step, NoNaNAfter10000StepsOfExplodingGenomes) {
    // Tangent hidden nodes, huge weights (sums overflow to inf, inf - inf is NaN inside the
    // network), recurrent self-loops.
    for (EffectClass cls : kAllClasses) {
        Effect e = busy_effect(cls, neat::Activation::Tangent, 5);
        e.settings.max_particles = 400;
        e.settings.emission_rate = 300.0f;
        e.settings.beams_per_system = 10;
        Rng rng(5);
        for (auto& c : e.genome.connections)
            c.weight = (rng.chance(0.5) ? 1.0 : -1.0) * 1e30 * rng.uniform(0.5, 1.0);
        e.genome.output_activation = neat::Activation::Tangent;
        ASSERT_EQ(check_effect(e), "");
        System sys(testing::checked(e), 5);
        EXPECT_GT(sys.program().num_state_slots, 0u) << class_name(cls);  // recurrent
        EXPECT_GT(sys.program().nodes.size(), sys.program().num_outputs + 3) << class_name(cls);
        for (int step = 0; step < 10000; ++step) {
            sys.step_fixed();
            if (step % 500 == 0) {
                ASSERT_TRUE(testing::all_finite(sys)) << class_name(cls) << " step " << step;
            }
        }
        EXPECT_TRUE(testing::all_finite(sys)) << class_name(cls);
        EXPECT_GT(sys.count(), 0u);
    }
}

TEST(Step, SameSeedGivesBitIdenticalState) {
    for (EffectClass cls : kAllClasses) {
        const Effect e = busy_effect(cls, neat::Activation::Sine, 6);
        System a(testing::checked(e), 42), b(testing::checked(e), 42), c(testing::checked(e), 43);
        for (int i = 0; i < 300; ++i) {
            a.step(1.0 / 60.0);
            b.step(1.0 / 60.0);
            c.step(1.0 / 60.0);
        }
        EXPECT_EQ(a.state_hash(), b.state_hash()) << class_name(cls);
        EXPECT_NE(a.state_hash(), c.state_hash()) << class_name(cls);
        EXPECT_GT(a.count(), 0u);
        a.restart(42);
        System fresh(testing::checked(e), 42);
        EXPECT_EQ(a.state_hash(), fresh.state_hash()) << class_name(cls);
        // ... and stays equal: nothing from before the restart (old trail rows) shows through.
        for (int i = 0; i < 40; ++i) {
            a.step(1.0 / 60.0);
            fresh.step(1.0 / 60.0);
        }
        EXPECT_EQ(a.state_hash(), fresh.state_hash()) << class_name(cls) << " 40 steps after the restart";
    }
}

TEST(Step, FrameRateIndependent30Versus144Fps) {
    for (EffectClass cls : kAllClasses) {
        const Effect e = busy_effect(cls, neat::Activation::Sine, 7);
        System slow(testing::checked(e), 7), fast(testing::checked(e), 7);
        for (int f = 0; f < 60; ++f) slow.step(1.0 / 30.0);   // 2 s
        for (int f = 0; f < 288; ++f) fast.step(1.0 / 144.0);  // 2 s
        EXPECT_EQ(slow.steps(), 120u);
        EXPECT_EQ(fast.steps(), 120u);
        ASSERT_EQ(slow.count(), fast.count()) << class_name(cls);
        const ElementView a = slow.elements(), b = fast.elements();
        for (size_t i = 0; i < slow.element_count(); ++i) {
            ASSERT_NEAR(a.px[i], b.px[i], 1e-4f);
            ASSERT_NEAR(a.py[i], b.py[i], 1e-4f);
            ASSERT_NEAR(a.pz[i], b.pz[i], 1e-4f);
            ASSERT_NEAR(a.r[i], b.r[i], 1e-4f);
        }
    }
}

TEST(Step, UnevenFramesAccumulate) {
    const Effect e = busy_effect(EffectClass::Generic, neat::Activation::Tanh, 8);
    System sys(testing::checked(e), 8);
    sys.step(0.01);
    EXPECT_EQ(sys.steps(), 0u);
    EXPECT_NEAR(sys.pending_time(), 0.01, 1e-12);
    sys.step(0.01);
    EXPECT_EQ(sys.steps(), 1u);
    sys.step(0.0);
    sys.step(-1.0);
    sys.step(std::nan(""));
    EXPECT_EQ(sys.steps(), 1u);
    sys.step(10.0);  // a stall: at most kMaxStepsPerCall steps
    EXPECT_EQ(sys.steps(), 1u + kMaxStepsPerCall);
}

TEST(Step, ThreadCountDoesNotChangeTheResult) {
    net::ThreadPool one(1), two(2);
    for (EffectClass cls : kAllClasses) {
        Effect e = busy_effect(cls, neat::Activation::Sine, 9);
        e.settings.max_particles = 20000;  // many chunks
        e.settings.emission_rate = 15000.0f;
        e.settings.beams_per_system = 2000;
        System a(testing::checked(e), 9), b(testing::checked(e), 9), c(testing::checked(e), 9);
        for (int i = 0; i < 90; ++i) {
            a.step_fixed(&one);
            b.step_fixed(&two);
            c.step_fixed(nullptr);
        }
        EXPECT_GT(a.element_count(), 5000u) << class_name(cls);
        EXPECT_EQ(a.state_hash(), b.state_hash()) << class_name(cls);
        EXPECT_EQ(a.state_hash(), c.state_hash()) << class_name(cls);
    }
}

TEST(Step, ASystemOutOfCacheIsTheSameForAnyThreadCount) {
    // Large enough that each chunk prefetches the next one's columns (and a trail's drop row):
    // the prefetches change nothing, and tasks' ends differ between thread counts.
    net::ThreadPool two(2);
    for (EffectClass cls : {EffectClass::Generic, EffectClass::Trail}) {
        Effect e = busy_effect(cls, neat::Activation::Sine, 4);
        e.settings.max_particles = 300000;
        e.settings.emission_rate = 300000.0f;
        e.settings.ttl_min = e.settings.ttl_max = 2.0f;  // full after a second
        if (cls == EffectClass::Trail) e.settings.trail_length = 4;  // 300k x 4 points
        System a(testing::checked(e), 4), b(testing::checked(e), 4);
        a.prefill();
        b.prefill();
        for (int i = 0; i < 12; ++i) {
            a.step_fixed(&two);
            b.step_fixed(nullptr);
        }
        ASSERT_TRUE(net::streams_from_memory(a.element_count() * 12 * sizeof(float))) << class_name(cls);
        EXPECT_EQ(a.state_hash(), b.state_hash()) << class_name(cls);
    }
}

TEST(Step, NineSystemsInParallelMatchEachAlone) {
    std::vector<std::unique_ptr<System>> par, alone;
    std::vector<System*> ptrs;
    for (int i = 0; i < 9; ++i) {
        const Effect e = busy_effect(kAllClasses[i % 4], neat::Activation::Sine, 100 + i);
        par.push_back(std::make_unique<System>(testing::checked(e), i));
        alone.push_back(std::make_unique<System>(testing::checked(e), i));
        ptrs.push_back(par.back().get());
    }
    net::ThreadPool pool(2);
    for (int f = 0; f < 100; ++f) step_systems(ptrs, 1.0 / 60.0, &pool);
    for (int i = 0; i < 9; ++i) {
        for (int f = 0; f < 100; ++f) alone[i]->step(1.0 / 60.0);
        EXPECT_EQ(par[i]->state_hash(), alone[i]->state_hash()) << i;
    }
    // Fewer systems than threads: each split across the pool; still the same.
    std::vector<System*> one = {par[0].get()};
    step_systems(one, 1.0 / 60.0, &pool);
    alone[0]->step(1.0 / 60.0);
    EXPECT_EQ(par[0]->state_hash(), alone[0]->state_hash());
}

TEST(Step, PrefillReachesSteadyStateCount) {
    for (EffectClass cls : {EffectClass::Generic, EffectClass::Plane, EffectClass::Trail}) {
        Effect e = busy_effect(cls, neat::Activation::Tanh, 10);
        e.settings.emission_rate = 1000.0f;
        e.settings.ttl_min = 1.0f;
        e.settings.ttl_max = 2.0f;
        System sys(testing::checked(e), 10);
        sys.prefill();
        EXPECT_EQ(sys.count(), 1500u);
        for (size_t o = 0; o < sys.count(); ++o) ASSERT_LT(sys.ages()[o], sys.ttls()[o]);
        for (int i = 0; i < 60; ++i) sys.step_fixed();
        EXPECT_NEAR(double(sys.count()), 1500.0, 250.0);  // stays near steady state
    }
}

}  // namespace
}  // namespace neatfx::fx
