// Read-back for renderers and the C API (elements, beams, quads, trails), the Bezier curve, and
// the state hash.
#include <algorithm>
#include <array>
#include <cstring>

#include "fx/system.h"

namespace neatfx::fx {

ElementView System::elements() const {
    const size_t n = element_count();
    auto span = [&](Col c) { return std::span<const float>(cols_[c].data(), n); };
    return {span(Px), span(Py), span(Pz), span(Vx), span(Vy), span(Vz), span(R),
            span(G),  span(B),  span(Size), span(Alpha), span(Rnd)};
}

Vec3 System::control_point(size_t beam, size_t k) const {
    const size_t e = beam * per_owner_ + k;
    return {cols_[Px][e], cols_[Py][e], cols_[Pz][e]};
}

BeamSample System::beam_sample(size_t beam, float t) const {
    std::array<Vec3, 64> pos, rgb, size_alpha;  // the curve's control values, per quantity
    const size_t K = std::min<size_t>(per_owner_, pos.size());
    for (size_t k = 0; k < K; ++k) {
        const size_t e = beam * per_owner_ + k;
        pos[k] = {cols_[Px][e], cols_[Py][e], cols_[Pz][e]};
        rgb[k] = {cols_[R][e], cols_[G][e], cols_[B][e]};
        size_alpha[k] = {cols_[Size][e], cols_[Alpha][e], 0.0f};
    }
    const BeamCurve curve = effect_.settings.beam_curve;
    const Vec3 p = curve_point(curve, {pos.data(), K}, t);
    const Vec3 c = curve_point(curve, {rgb.data(), K}, t);
    const Vec3 sa = curve_point(curve, {size_alpha.data(), K}, t);
    // A spline can overshoot its points: colours and alpha stay in 0..1, sizes non-negative.
    return {p, std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f), std::clamp(c.z, 0.0f, 1.0f),
            std::max(sa.x, 0.0f), std::clamp(sa.y, 0.0f, 1.0f)};
}

Vec3 System::beam_point(size_t beam, float t) const { return beam_sample(beam, t).position; }

Vec3 curve_point(BeamCurve curve, std::span<const Vec3> points, float t) {
    const size_t n = std::min<size_t>(points.size(), 64);
    if (curve == BeamCurve::Bezier || n < 2) return bezier_point(points.first(n), t);
    const float x = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(n - 1);
    const size_t i = std::min<size_t>(static_cast<size_t>(x), n - 2);
    const float u = x - static_cast<float>(i);
    const Vec3 p1 = points[i], p2 = points[i + 1];
    if (curve == BeamCurve::Polyline) return lerp(p1, p2, u);
    // Catmull-Rom (uniform), the ends repeated.
    const Vec3 p0 = i > 0 ? points[i - 1] : p1;
    const Vec3 p3 = i + 2 < n ? points[i + 2] : p2;
    const float u2 = u * u, u3 = u2 * u;
    const float w0 = -0.5f * u3 + u2 - 0.5f * u, w1 = 1.5f * u3 - 2.5f * u2 + 1.0f;
    const float w2 = -1.5f * u3 + 2.0f * u2 + 0.5f * u, w3 = 0.5f * u3 - 0.5f * u2;
    return p0 * w0 + p1 * w1 + p2 * w2 + p3 * w3;
}

Vec3 bezier_point(std::span<const Vec3> control, float t) {
    std::array<Vec3, 64> p;
    const size_t n = std::min<size_t>(control.size(), p.size());
    if (n == 0) return {};
    std::copy_n(control.begin(), n, p.begin());
    for (size_t level = n - 1; level > 0; --level)
        for (size_t i = 0; i < level; ++i) p[i] = lerp(p[i], p[i + 1], t);
    return p[0];
}

Vec3 System::corner(size_t quad, size_t c) const {
    const size_t e = quad * 4 + c;
    return {cols_[Px][e], cols_[Py][e], cols_[Pz][e]};
}

size_t System::trail_count(size_t particle) const {
    if (effect_.cls != EffectClass::Trail) return 0;
    const size_t L = effect_.settings.trail_length;
    const uint64_t since_birth = trail_drops_ - trail_birth_[particle];
    const size_t drops = static_cast<size_t>(std::min<uint64_t>(since_birth, L));
    size_t k = 0;
    // Newest first; ages grow with k, so stop at the first point past its life.
    while (k < drops) {
        const size_t row = (trail_head_ + L - 1 - k) % L;
        const float age = static_cast<float>((steps_ - 1 - trail_row_step_[row]) * kFixedStep);
        if (age >= trail_life_) break;
        ++k;
    }
    return k;
}

TrailPoint System::trail_point(size_t particle, size_t k) const {
    const size_t L = effect_.settings.trail_length;
    const size_t row = (trail_head_ + L - 1 - k) % L;
    const size_t i = row * capacity_ + particle;
    TrailPoint p;
    p.position = {trail_[TX][i], trail_[TY][i], trail_[TZ][i]};
    p.r = trail_[TR][i];
    p.g = trail_[TG][i];
    p.b = trail_[TB][i];
    p.age = static_cast<float>((steps_ - 1 - trail_row_step_[row]) * kFixedStep);
    const float left = std::max(0.0f, 1.0f - p.age / trail_life_);
    p.size = trail_[TSize][i] * left;
    p.alpha = trail_[TAlpha][i] * left;
    return p;
}

namespace {

struct Fnv {
    uint64_t h = 0xcbf29ce484222325ull;
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    }
    template <class T>
    void value(const T& v) { bytes(&v, sizeof v); }
    template <class V>
    void range(const V& v, size_t n) { bytes(v.data(), n * sizeof(typename V::value_type)); }
};

}  // namespace

uint64_t System::state_hash() const {
    Fnv f;
    f.value(count_);
    f.value(steps_);
    f.value(time_);
    f.value(accumulator_);
    f.value(emission_.accumulator);
    f.value(emission_.next_burst);
    f.value(position_);
    f.value(rng_.s);
    const size_t n = element_count();
    for (const auto& c : cols_) f.range(c, n);
    for (const auto& c : state_) f.range(c, n);
    f.range(age_, count_);
    f.range(ttl_, count_);
    if (effect_.cls == EffectClass::Trail) {
        f.value(trail_head_);
        f.value(trail_drops_);
        f.value(trail_clock_);
        f.range(trail_row_step_, trail_row_step_.size());
        f.range(trail_birth_, count_);
        for (const auto& c : trail_)
            for (size_t r = 0; r < trail_row_step_.size(); ++r)
                f.bytes(c.data() + r * capacity_, count_ * sizeof(float));
    }
    return f.h;
}

}  // namespace neatfx::fx
