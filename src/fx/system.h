// A running effect: one instance of an Effect at a position, its particles in structure-of-arrays
// columns (system space), its own seeded generator and its compiled network. One simulation code
// for the editor, the CLI and the game runtime. Elements and owners, the step order and the
// threading are in docs/architecture.md ("The simulation").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "fx/aligned.h"
#include "fx/class_trail.h"
#include "fx/effect.h"
#include "fx/effect_class.h"
#include "fx/kernels.h"
#include "fx/layout.h"
#include "fx/vec3.h"
#include "neat/random.h"
#include "net/batched.h"
#include "net/thread_pool.h"

namespace neatfx::fx {

/// The internal simulation step, seconds (the T of P_t = P_{t-1} + S*V*T).
inline constexpr double kFixedStep = 1.0 / 60.0;
/// step(dt) runs at most this many internal steps per call; longer stalls drop the excess.
inline constexpr int kMaxStepsPerCall = 15;

/// Seconds a trail point lives: trail_length drops, at most one per internal step, trail_interval
/// apart (System::trail_life; the exports and the web preview read it from the settings alone).
double trail_life(const EffectSettings& s);

/// The emission clock of a system: how many owners are due at each internal step (bursts, and the
/// rate with its fractions carried over): fx::System's, and the one a host of the generated GLSL
/// compute shader (shader/generate.h) uses to set its u_emit.
struct EmissionClock {
    double accumulator = 0.0;  ///< fraction of an owner carried to the next step
    double next_burst = 0.0;   ///< seconds, time of the next burst
    /// Owners due in the internal step that starts at `time` seconds, before any cap.
    size_t due(const EffectSettings& s, double time);
};

/// Read-only spans over the live elements' columns (length element_count()), system space.
struct ElementView {
    std::span<const float> px, py, pz;  ///< position relative to the system, units
    std::span<const float> vx, vy, vz;  ///< velocity of the last step, units/s (before S)
    std::span<const float> r, g, b;     ///< colour, each 0..1
    std::span<const float> size;        ///< particle_size, or driven by the Size output
    std::span<const float> alpha;       ///< 1, or driven by the A output, 0..1
    std::span<const float> random;      ///< the owner's random constant, -1..1
};

/// A point on a beam's curve, as the renderer and the C API draw it.
struct BeamSample {
    Vec3 position;   ///< system space
    float r, g, b;   ///< colour, each 0..1
    float size;      ///< ribbon width at this point, units
    float alpha;     ///< 0..1
};

class System {
public:
    /// An instance of `effect` at `position` with its generator seeded by `seed`; allocates every
    /// column for the class capacity. Beams are born at once.
    System(const CheckedEffect& effect, uint64_t seed, Vec3 position = {});
    System(System&&) noexcept;
    System& operator=(System&&) noexcept;
    ~System();

    /// Advances by `dt` seconds of frame time (usually 1/30..1/144): runs the whole internal
    /// steps that fit (at most kMaxStepsPerCall); the rest waits for the next call. dt <= 0 or
    /// NaN does nothing. With a pool, one system's elements are split across its threads.
    void step(double dt, net::ThreadPool* pool = nullptr);

    /// Runs exactly one internal step of kFixedStep seconds.
    void step_fixed(net::ThreadPool* pool = nullptr);

    /// Fills the system to its steady-state count, min(max, rate * mean ttl) owners, with ages
    /// uniform over their lives and positions from the generation shape (as if it had run for a
    /// while, without simulating it); beams get random ages. For benches and editor previews.
    void prefill();

    /// Back to time 0 with no particles (beams reborn), the generator reseeded with `seed`.
    void restart(uint64_t seed);

    /// Moves the system to `p` (world units). carry_particles = false keeps live particles at
    /// their world positions (their system-space positions shift by the move); true moves them
    /// with the system.
    void set_position(Vec3 p, bool carry_particles = false);
    Vec3 position() const { return position_; }

    const Effect& effect() const { return effect_; }
    EffectClass effect_class() const { return effect_.cls; }
    const ClassInfo& class_info() const { return *info_; }  ///< the class's description
    const EffectSettings& settings() const { return effect_.settings; }
    const NetworkLayout& layout() const { return layout_; }
    const net::Program& program() const;

    double time() const { return time_; }                 ///< seconds since start (steps * T)
    uint64_t steps() const { return steps_; }              ///< internal steps run
    double pending_time() const { return accumulator_; }  ///< frame time not yet stepped, s

    size_t count() const { return count_; }  ///< live owners: particles, beams or quads
    size_t capacity() const { return capacity_; }  ///< most owners at once
    size_t elements_per_owner() const { return per_owner_; }  ///< 1, control_points or 4
    size_t element_count() const { return count_ * per_owner_; }  ///< network lanes now

    /// Spans over the live elements (see ElementView). Valid until the next step.
    ElementView elements() const;
    std::span<const float> ages() const { return {age_.data(), count_}; }  ///< per owner, s
    std::span<const float> ttls() const { return {ttl_.data(), count_}; }  ///< per owner, s

    /// Beam: control point k of beam `beam` (system space).
    Vec3 control_point(size_t beam, size_t k) const;
    /// Beam: the point at t in [0, 1] of the beam's curve (settings().beam_curve) through its
    /// control points, with the colour, size and alpha blended along the same curve.
    BeamSample beam_sample(size_t beam, float t) const;
    /// Beam: beam_sample(beam, t).position.
    Vec3 beam_point(size_t beam, float t) const;
    /// Beam: the target, system space (= settings().beam_target).
    Vec3 beam_target() const { return effect_.settings.beam_target; }
    /// Beam: moves the target (offset from the system, units, each within +-1000; a game aims
    /// it at an enemy). Read afresh every step, so beams bend towards it from the next step.
    void set_beam_target(Vec3 offset) { effect_.settings.beam_target = offset; }

    /// Plane: corner c (0..3, counter-clockwise seen from +y) of quad `quad`, system space.
    Vec3 corner(size_t quad, size_t c) const;

    /// Trail: the number of live trail points behind `particle` (0..trail_length).
    size_t trail_count(size_t particle) const;
    /// Trail: trail point k of `particle`, k = 0 the newest, k < trail_count(particle).
    TrailPoint trail_point(size_t particle, size_t k) const;
    /// Trail: seconds a trail point lives (trail_length * max(trail_interval, kFixedStep)).
    float trail_life() const { return trail_.life(); }

    /// 64-bit FNV-1a over the whole simulation state (live columns, trails, time, generator):
    /// equal states hash equal. For determinism tests.
    uint64_t state_hash() const;

private:
    enum Col : int { Px, Py, Pz, Vx, Vy, Vz, R, G, B, Size, Alpha, Rnd, kCols };

    struct ThreadScratch;
    void allocate();
    void ensure_threads(size_t threads);
    void emit();
    void spawn(size_t count_to_add);
    void init_owner(size_t o);
    void update_chunk(size_t chunk, size_t thread, bool prefetch_next);
    const float* life_fractions(size_t o0, size_t n, ThreadScratch& sc) const;
    const float* gravity_ages(size_t o0, size_t n, ThreadScratch& sc) const;
    void resolve_deaths(size_t num_chunks);
    void move_owner(size_t from, size_t to);
    float* col(Col c) { return cols_[c].data(); }
    const float* col(Col c) const { return cols_[c].data(); }

    Effect effect_;
    const ClassInfo* info_;  ///< class_info(effect_.cls)
    NetworkLayout layout_;
    Vec3 position_;
    Rng rng_;

    size_t per_owner_ = 1;
    size_t capacity_ = 0;      ///< owners
    size_t count_ = 0;         ///< live owners
    size_t chunk_owners_ = 1;  ///< owners per update chunk
    double time_ = 0.0;
    uint64_t steps_ = 0;
    double accumulator_ = 0.0;
    EmissionClock emission_;
    bool squash_ = true;   ///< outputs bounded by tanh (else their activation keeps them in [-1, 1])
    kernels::Look look_;   ///< the look pass's constants: bounds, outputs, fades, growth

    std::array<AlignedVector<float>, kCols> cols_;  ///< per element
    std::vector<AlignedVector<float>> state_;     ///< per element, one per network state slot
    AlignedVector<float> age_, ttl_;              ///< per owner
    std::vector<uint32_t> dead_;                  ///< per chunk: owners that died this step
    std::vector<uint32_t> dead_list_;  ///< per owner slot: chunk c lists its dead from c*C on

    TrailRing trail_;  ///< trail: the ring of trail points (fx/class_trail.h)

    std::vector<std::unique_ptr<net::BatchedNetwork>> nets_;  ///< one per pool thread
    std::vector<std::unique_ptr<ThreadScratch>> scratch_;     ///< one per pool thread
};

/// Steps several systems by `dt` (the editor's nine): spread over the pool one system per task
/// when there are at least as many systems as threads, else one after another, each split across
/// the pool. Same result as stepping each alone, for any thread count.
void step_systems(std::span<System* const> systems, double dt, net::ThreadPool* pool = nullptr);

/// The point at t in [0, 1] of the Bezier curve with these control points (de Casteljau;
/// at most 64 points). Empty span: the origin.
Vec3 bezier_point(std::span<const Vec3> control, float t);

/// The point at t in [0, 1] of the curve of kind `curve` through these points: the Bezier curve,
/// a uniform Catmull-Rom spline through every point, or straight segments (at most 64 points).
Vec3 curve_point(BeamCurve curve, std::span<const Vec3> points, float t);

}  // namespace neatfx::fx
