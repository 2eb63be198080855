// Framing over an effect's life (render/framing.h): a tall effect whose particles keep rising
// after the first seconds fits whole in views of every shape at every moment, and every view
// of one effect looks at it the same way. No GL needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fx/system.h"
#include "render/framing.h"
#include "tests/fx/fx_test_util.h"

namespace neatfx::render {
namespace {

/// A column of particles rising at about 1.5 units/s for 3.5 to 4.5 s: about 7 units tall once
/// the oldest are 4.5 s old, but less than 5 at 3 s, where the framing once took its one look.
fx::CheckedEffect tall_effect() {
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    s.ttl_min = 3.5f;
    s.ttl_max = 4.5f;
    s.shape_size = {0.2f, 0.2f, 0.2f};
    return fx::testing::wired_effect(fx::EffectClass::Generic, s, {{"bias", "Vy", 1.0}, {"Px", "Vx", 0.3}, {"bias", "R", 1.0}});
}

/// The p-th percentile (0..100) of the elements' positions on `axis` (0 x, 1 y, 2 z).
float percentile(const fx::ElementView& e, int axis, int p) {
    const std::span<const float> src = axis == 0 ? e.px : axis == 1 ? e.py : e.pz;
    std::vector<float> v(src.begin(), src.end());
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, v.size() * static_cast<size_t>(p) / 100)];
}

TEST(Framing, ATallEffectFitsWholeInEveryViewAtEveryMoment) {
    const fx::CheckedEffect effect = tall_effect();
    const Bounds box = effect_bounds(effect, 1);
    const std::vector<float> aspects = {1.5f, 0.6f, 2.5f};  // a grid cell, a tall zoom view, a wide one
    std::vector<OrbitCamera> cams;
    for (const float aspect : aspects) cams.push_back(frame_bounds(box, kDefaultFovDeg, aspect));
    // Every view looks at the same point from the same side: only the distance follows the shape.
    for (const OrbitCamera& c : cams) {
        EXPECT_EQ(c.target, cams[0].target);
        EXPECT_EQ(c.yaw_deg, cams[0].yaw_deg);
        EXPECT_EQ(c.pitch_deg, cams[0].pitch_deg);
    }
    EXPECT_GE(cams[1].distance, cams[0].distance);  // a narrow view stands back as far or further

    fx::System sys(effect, 1);
    float top_at_3s = 0.0f, top = 0.0f;
    while (sys.steps() < 1200) {  // 20 s, more than twice the framing run
        for (int k = 0; k < 6; ++k) sys.step_fixed();
        const fx::ElementView e = sys.elements();
        if (e.px.size() < 20) continue;
        for (int a = 0; a < 3; ++a) {  // the box holds the middle 96% of every snapshot
            EXPECT_GE(percentile(e, a, 2), box.lo[a] - 0.05f) << "axis " << a << " at step " << sys.steps();
            EXPECT_LE(percentile(e, a, 98), box.hi[a] + 0.05f) << "axis " << a << " at step " << sys.steps();
        }
        top = std::max(top, percentile(e, 1, 98));
        if (sys.steps() == 180) top_at_3s = percentile(e, 1, 98);
        for (size_t v = 0; v < cams.size(); ++v) {
            const float aspect = aspects[v];
            const glm::mat4 m = cams[v].projection(aspect) * cams[v].view();
            size_t inside = 0;
            for (size_t i = 0; i < e.px.size(); ++i) {
                const glm::vec4 clip = m * glm::vec4(e.px[i], e.py[i], e.pz[i], 1.0f);
                inside += clip.w > 0.0f && std::abs(clip.x / clip.w) <= 1.0f && std::abs(clip.y / clip.w) <= 1.0f;
            }
            EXPECT_GE(double(inside) / double(e.px.size()), 0.96) << "aspect " << aspect << " at step " << sys.steps();
        }
    }
    // The case the framing is for: one look at 3 s would have cut off the top that comes later.
    EXPECT_GT(top, 6.0f);
    EXPECT_LT(top_at_3s, top - 1.5f);
    EXPECT_GE(box.hi.y, top);
}

TEST(Framing, TheRunCoversALifeAndALoop) {
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    s.ttl_max = 2.5f;
    EXPECT_DOUBLE_EQ(framing_seconds(s), 5.0);  // no time input: the longest life twice
    s.input_time = true;
    s.loop_period = 6.0f;
    EXPECT_DOUBLE_EQ(framing_seconds(s), 8.5);  // a life, then one loop
    s.time_mode = fx::TimeMode::SinceStart;
    EXPECT_DOUBLE_EQ(framing_seconds(s), 5.0);  // no loop: a life more
    s.burst_count = 100;
    s.burst_interval = 4.0f;
    EXPECT_DOUBLE_EQ(framing_seconds(s), 6.5);  // at least one burst interval
    s.ttl_min = 1.0f;
    s.ttl_max = 1.0f;
    s.burst_count = 0;
    EXPECT_DOUBLE_EQ(framing_seconds(s), kMinFramingSeconds);
    s.ttl_max = 3000.0f;
    EXPECT_DOUBLE_EQ(framing_seconds(s), kMaxFramingSeconds);
}

TEST(Framing, TheUnionHoldsEveryBox) {
    const Bounds a{{-1.0f, 0.0f, -2.0f}, {1.0f, 3.0f, 0.5f}}, b{{0.0f, -4.0f, -1.0f}, {2.0f, 1.0f, 1.0f}};
    const Bounds both[] = {a, b};
    const Bounds u = bounds_union(both);
    EXPECT_EQ(u.lo, glm::vec3(-1.0f, -4.0f, -2.0f));
    EXPECT_EQ(u.hi, glm::vec3(2.0f, 3.0f, 1.0f));
    EXPECT_EQ(bounds_union({}).lo, glm::vec3(0.0f));
}

}  // namespace
}  // namespace neatfx::render
