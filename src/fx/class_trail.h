// The trail class's own state: the ring buffer of trail points a trail System holds beside its
// particle columns, with one system-wide drop clock. Its code is fx/class_trail.cpp; the System
// calls it where ClassInfo::trails says so (docs/architecture.md, "The simulation").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fx/aligned.h"
#include "fx/settings.h"
#include "fx/vec3.h"

namespace neatfx::fx {

/// One trail point, as the renderer draws it.
struct TrailPoint {
    Vec3 position;        ///< system space
    float r, g, b;        ///< the colour its particle had when it was dropped
    float size;           ///< shrinks linearly to 0 over its life
    float alpha;          ///< fades linearly to 0 over its life
    float age;            ///< seconds since it was dropped
};

/// The columns a drop copies: one chunk's particles after this step's move and look.
struct TrailSource {
    const float *px, *py, *pz, *r, *g, *b, *size, *alpha;
};

/// Every trail_interval (a system-wide clock) all particles drop a point into ring row head, so
/// a drop is a sequential copy of the columns into one row, not a scattered write per particle.
/// Row r holds particle o's point at r * capacity + o; particle o's points are the rows written
/// since its birth (at most trail_length).
class TrailRing {
public:
    /// trail_length rows of `capacity` particles, and the points' life (fx::trail_life).
    void allocate(size_t capacity, const EffectSettings& s);
    /// Back to no drops, every row cleared (a restarted system hashes as a new one).
    void restart();
    /// The drop clock of internal step `step`: whether this step drops (at most one a step).
    void tick(uint64_t step);
    bool dropping() const { return drop_now_; }
    /// This step's drop of the `n` particles from `first`: their columns into the head row, the
    /// size times trail_size. Before deaths, so a particle dying now leaves its last point in a
    /// row nobody reads.
    void drop(size_t first, const TrailSource& src, size_t n);
    static constexpr size_t kRowColumns = 8;  ///< columns of a row (a trail point's floats)
    /// The head row's columns from particle `first`, where this step's drop writes (to prefetch).
    template <class Out>
    void drop_columns(size_t first, Out& out) const {
        for (const auto& c : cols_) out.push_back(c.data() + head_ * capacity_ + first);
    }
    /// After every chunk has dropped: the head moves on.
    void advance();
    /// Particle o was born now: its points are the rows from here on.
    void born(size_t o) { birth_[o] = drops_; }
    /// Particle `from`'s points become particle `to`'s (swap-with-last compaction).
    void move_owner(size_t from, size_t to);
    /// Moves the first `count` particles' points by -d (the system moved, they stay in the world).
    void shift(Vec3 d, size_t count);
    /// The live points behind `particle` after `steps` internal steps, newest first.
    size_t count(size_t particle, uint64_t steps) const;
    TrailPoint point(size_t particle, size_t k, uint64_t steps) const;
    float life() const { return life_; }

    /// Feeds the ring's state for the first `count` particles to the hash `h` (System::state_hash).
    template <class Hash>
    void hash(Hash& h, size_t count) const {
        h.value(head_);
        h.value(drops_);
        h.value(clock_);
        h.range(row_step_, row_step_.size());
        h.range(birth_, count);
        for (const auto& c : cols_)
            for (size_t r = 0; r < row_step_.size(); ++r) h.bytes(c.data() + r * capacity_, count * sizeof(float));
    }

private:
    enum Col : int { TX, TY, TZ, TR, TG, TB, TSize, TAlpha, kCols };
    static_assert(kCols == kRowColumns);
    std::array<AlignedVector<float>, kCols> cols_;  ///< per row and particle
    std::vector<uint32_t> row_step_;  ///< per row: internal step of its drop
    std::vector<uint64_t> birth_;     ///< per particle: drops_ when it was born
    size_t capacity_ = 0;             ///< particles per row
    float interval_ = 0.0f;           ///< trail_interval, seconds
    float size_ = 0.0f;               ///< trail_size
    float life_ = 0.0f;               ///< seconds a point lives
    size_t head_ = 0;                 ///< next row to write
    uint64_t drops_ = 0;              ///< drops so far (rows written)
    double clock_ = 0.0;              ///< seconds since the last drop
    bool drop_now_ = false;           ///< this step drops (decided before the pass)
};

}  // namespace neatfx::fx
