// The trail class: generic particles that drop trail points behind them. Its description, its
// ring of trail points (fx/class_trail.h: the drop clock, the drop, compaction, read-back) and
// the points' life; its particles are born and move as generic ones (fx/class_generic.cpp).
#include "fx/class_trail.h"

#include <algorithm>
#include <cstring>

#include "fx/class_step.h"
#include "fx/system.h"

namespace neatfx::fx {

const ClassInfo& trail_info() {
    static const ClassInfo info{
        .cls = EffectClass::Trail,
        .name = "trail",
        .help = "Trail: particles left behind a moving point, like a comet or a sword swing",
        .noun = "trail",
        .geometry = Geometry::Particles,
        .emits = true,
        .trails = true,
        .planar = false,
        .distance = Input::Dc,
        .engine_refusal = "the trail class (trail points dropped behind every particle)",
        .engine_heads = true,
    };
    return info;
}

double trail_life(const EffectSettings& s) {
    return s.trail_length * std::max<double>(s.trail_interval, kFixedStep);
}

void TrailRing::allocate(size_t capacity, const EffectSettings& s) {
    capacity_ = capacity;
    for (auto& c : cols_) c.assign(capacity * s.trail_length, 0.0f);
    row_step_.assign(s.trail_length, 0);
    birth_.assign(capacity, 0);
    interval_ = s.trail_interval;
    size_ = s.trail_size;
    life_ = static_cast<float>(trail_life(s));
}

void TrailRing::restart() {
    head_ = 0;
    drops_ = 0;
    clock_ = 0.0;
    drop_now_ = false;
    std::fill(row_step_.begin(), row_step_.end(), 0u);
    // Old rows are never drawn (a particle's points are the rows since its birth), but clearing
    // them makes a restarted system the same state as a new one (state_hash).
    for (auto& col : cols_) std::fill(col.begin(), col.end(), 0.0f);
}

void TrailRing::tick(uint64_t step) {
    // One system-wide drop clock; the slack absorbs float drift; at most one drop a step.
    const double interval = interval_;
    clock_ += kFixedStep;
    drop_now_ = clock_ >= interval - 1e-6;
    if (drop_now_) {
        clock_ = std::min(clock_ - interval, interval);
        row_step_[head_] = static_cast<uint32_t>(step);
    }
}

void TrailRing::drop(size_t first, const TrailSource& src, size_t n) {
    const size_t row = head_ * capacity_ + first;
    const size_t bytes = n * sizeof(float);
    std::memcpy(cols_[TX].data() + row, src.px, bytes);
    std::memcpy(cols_[TY].data() + row, src.py, bytes);
    std::memcpy(cols_[TZ].data() + row, src.pz, bytes);
    std::memcpy(cols_[TR].data() + row, src.r, bytes);
    std::memcpy(cols_[TG].data() + row, src.g, bytes);
    std::memcpy(cols_[TB].data() + row, src.b, bytes);
    std::memcpy(cols_[TAlpha].data() + row, src.alpha, bytes);
    float* tsz = cols_[TSize].data() + row;
    for (size_t i = 0; i < n; ++i) tsz[i] = src.size[i] * size_;
}

void TrailRing::advance() {
    if (!drop_now_) return;
    head_ = (head_ + 1) % row_step_.size();
    ++drops_;
    drop_now_ = false;
}

void TrailRing::move_owner(size_t from, size_t to) {
    const size_t L = row_step_.size();
    for (auto& c : cols_)
        for (size_t r = 0; r < L; ++r) c[r * capacity_ + to] = c[r * capacity_ + from];
    birth_[to] = birth_[from];
}

void TrailRing::shift(Vec3 d, size_t count) {
    for (size_t r = 0; r < row_step_.size(); ++r)
        for (size_t o = 0; o < count; ++o) {
            cols_[TX][r * capacity_ + o] -= d.x;
            cols_[TY][r * capacity_ + o] -= d.y;
            cols_[TZ][r * capacity_ + o] -= d.z;
        }
}

size_t TrailRing::count(size_t particle, uint64_t steps) const {
    const size_t L = row_step_.size();
    const uint64_t since_birth = drops_ - birth_[particle];
    const size_t drops = static_cast<size_t>(std::min<uint64_t>(since_birth, L));
    size_t k = 0;
    // Newest first; ages grow with k, so stop at the first point past its life.
    while (k < drops) {
        const size_t row = (head_ + L - 1 - k) % L;
        const float age = static_cast<float>((steps - 1 - row_step_[row]) * kFixedStep);
        if (age >= life_) break;
        ++k;
    }
    return k;
}

TrailPoint TrailRing::point(size_t particle, size_t k, uint64_t steps) const {
    const size_t L = row_step_.size();
    const size_t row = (head_ + L - 1 - k) % L;
    const size_t i = row * capacity_ + particle;
    TrailPoint p;
    p.position = {cols_[TX][i], cols_[TY][i], cols_[TZ][i]};
    p.r = cols_[TR][i];
    p.g = cols_[TG][i];
    p.b = cols_[TB][i];
    p.age = static_cast<float>((steps - 1 - row_step_[row]) * kFixedStep);
    const float left = std::max(0.0f, 1.0f - p.age / life_);
    p.size = cols_[TSize][i] * left;
    p.alpha = cols_[TAlpha][i] * left;
    return p;
}

}  // namespace neatfx::fx
