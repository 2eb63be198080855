// The network's time input T (fx::time_input): a loop phase that repeats every loop period, smooth
// across the seam, so a looping effect never drifts; "since start" keeps the seconds of old files.
#include <gtest/gtest.h>

#include <cmath>

#include "fx/layout.h"
#include "fx/system.h"
#include "fx_test_util.h"

namespace neatfx::fx {
namespace {

using testing::wired_effect;

EffectSettings timed(TimeMode mode, float period) {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.input_time = true;
    s.time_mode = mode;
    s.loop_period = period;
    return s;
}

TEST(Time, NewEffectsLoop) {
    for (int c = 0; c < kEffectClassCount; ++c) {
        const EffectSettings s = default_settings(static_cast<EffectClass>(c));
        EXPECT_EQ(s.time_mode, TimeMode::Loop);
        EXPECT_GE(s.loop_period, 1.0f);
    }
}

TEST(Time, TheLoopPhaseRepeatsEveryPeriodAndIsSmoothAcrossTheSeam) {
    for (const float period : {0.5f, 1.0f, 2.75f, 8.0f, 60.0f}) {
        const EffectSettings s = timed(TimeMode::Loop, period);
        for (double t = 0.0; t < 3.0 * period + 200.0; t += 0.37) {
            const float a = time_input(s, t);
            ASSERT_GE(a, -1.0f);
            ASSERT_LE(a, 1.0f);
            for (int k = 1; k <= 3; ++k) ASSERT_NEAR(time_input(s, t + k * double(period)), a, 2e-5) << period << " " << t;
        }
        // It goes round once per period: a quarter in it is at the top, three quarters at the bottom.
        EXPECT_NEAR(time_input(s, 0.25 * period), 1.0f, 1e-6);
        EXPECT_NEAR(time_input(s, 0.75 * period), -1.0f, 1e-6);
        // No jump where it comes round: one 1/60 s step moves it no more than its slope allows.
        const double slope = 2.0 * 3.14159265358979 / period;
        EXPECT_LE(std::abs(time_input(s, period + kFixedStep) - time_input(s, period - kFixedStep)),
                  2.0 * kFixedStep * slope * 1.001);
    }
}

TEST(Time, SinceStartIsTheSecondsThemselves) {
    const EffectSettings s = timed(TimeMode::SinceStart, 2.0f);
    for (const double t : {0.0, 1.5, 2.0, 40.0, 1000.25}) EXPECT_EQ(time_input(s, t), static_cast<float>(t));
}

/// The red of every particle when only T drives the colour (all alive particles share it).
float red_now(const System& sys) {
    const ElementView e = sys.elements();
    EXPECT_FALSE(e.r.empty());
    float r = e.r.empty() ? 0.0f : e.r[0];
    for (float x : e.r) EXPECT_FLOAT_EQ(x, r);
    return r;
}

// In a System: the network sees the same T at t and t + P, so an effect whose colour follows T
// shows the same colour a loop later; since the start, the colour keeps moving.
TEST(Time, ALoopingSystemShowsTheSameColourALoopLaterAndASinceStartOneDrifts) {
    constexpr float kPeriod = 2.0f;  // 120 steps
    const uint64_t loop_steps = static_cast<uint64_t>(std::llround(kPeriod / kFixedStep));
    for (const TimeMode mode : {TimeMode::Loop, TimeMode::SinceStart}) {
        System sys(wired_effect(EffectClass::Generic, timed(mode, kPeriod), {{"T", "R", 0.3}}), 3);
        std::vector<float> first;
        for (int step = 0; step < 4 * static_cast<int>(loop_steps); ++step) {
            sys.step_fixed();
            if (sys.steps() < 60) continue;  // particles alive
            const float r = red_now(sys);
            if (sys.steps() < 60 + loop_steps) {
                first.push_back(r);
            } else if (mode == TimeMode::Loop) {
                ASSERT_NEAR(r, first[(sys.steps() - 60) % loop_steps], 1e-5) << "step " << sys.steps();
            }
        }
        if (mode == TimeMode::SinceStart) {  // 0.3 s of red per second: it has moved a loop later
            System again(wired_effect(EffectClass::Generic, timed(mode, kPeriod), {{"T", "R", 0.3}}), 3);
            while (again.steps() < 60 + loop_steps) again.step_fixed();
            EXPECT_GT(std::abs(red_now(again) - first[0]), 0.05f);
        }
    }
}

}  // namespace
}  // namespace neatfx::fx
