// System lifecycle: construction, stepping, emission, death and compaction, prefill, position,
// and step_systems. The per-chunk network pass is fx/system_update.cpp; read-back and hashing
// are fx/system_readback.cpp; what is the class's is asked of fx/effect_class.h.
#include "fx/system.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "fx/class_step.h"
#include "fx/system_scratch.h"
#include "net/activation.h"

namespace neatfx::fx {

System::System(const CheckedEffect& effect, uint64_t seed, Vec3 position)
    : effect_(effect.get()), info_(&fx::class_info(effect_.cls)), position_(position), rng_(seed) {
    layout_ = effect_layout(effect_);
    const EffectSettings& s = effect_.settings;
    squash_ = !net::within_unit(effect_.genome.output_activation);
    // The look pass's constants. The life curves (docs/architecture.md, "Life") run when they
    // change something (else the columns stay as set): x_in = life / fade_in and x_out =
    // (1 - life) / fade_out, each capped at 1 (1 throughout when that fade is off).
    look_.squash = squash_;
    look_.net_size = layout_.has(Output::Size);
    look_.net_alpha = layout_.has(Output::A);
    look_.curves = s.fade_in > 0.0f || s.fade_out > 0.0f || s.size_start != 1.0f || s.size_end != 1.0f;
    look_.base_size = s.particle_size;
    look_.in_scale = s.fade_in > 0.0f ? 1.0f / s.fade_in : 0.0f;
    look_.in_bias = s.fade_in > 0.0f ? 0.0f : 1.0f;
    look_.out_scale = s.fade_out > 0.0f ? 1.0f / s.fade_out : 0.0f;
    look_.out_bias = s.fade_out > 0.0f ? 0.0f : 1.0f;
    look_.grow0 = s.size_start;
    look_.grow1 = s.size_end - s.size_start;
    nets_.push_back(std::make_unique<net::BatchedNetwork>(
        net::compile(effect_.genome, layout_.io_names())));
    allocate();
    restart(seed);
}

System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;
System::~System() = default;

const net::Program& System::program() const { return nets_.front()->program(); }

void System::allocate() {
    const EffectSettings& s = effect_.settings;
    per_owner_ = fx::elements_per_owner(effect_.cls, s);
    capacity_ = owner_capacity(effect_.cls, s);
    const size_t elements = capacity_ * per_owner_;
    for (auto& c : cols_) c.assign(elements, 0.0f);
    state_.assign(program().num_state_slots, AlignedVector<float>(elements, 0.0f));
    age_.assign(capacity_, 0.0f);
    ttl_.assign(capacity_, 0.0f);
    // Chunks hold whole owners and about one network block of elements, a multiple of 16 owners
    // (and so of 16 elements): with cache-aligned columns no two chunks share a cache line.
    chunk_owners_ = std::max<size_t>(16, nets_.front()->block_lanes() / per_owner_ / 16 * 16);
    dead_.assign((capacity_ + chunk_owners_ - 1) / chunk_owners_, 0);
    dead_list_.assign(capacity_, 0);
    if (info_->trails) trail_.allocate(capacity_, s);
    ensure_threads(1);
}

void System::ensure_threads(size_t threads) {
    while (nets_.size() < threads)
        nets_.push_back(std::make_unique<net::BatchedNetwork>(program()));
    const size_t lanes = chunk_owners_ * per_owner_;
    while (scratch_.size() < threads) {
        auto s = std::make_unique<ThreadScratch>();
        for (auto& c : s->cols) c.assign(lanes, 0.0f);
        s->state.assign(state_.size(), nullptr);
        s->next.reserve(kCols + state_.size() + 2 + TrailRing::kRowColumns);
        scratch_.push_back(std::move(s));
    }
}

void System::restart(uint64_t seed) {
    rng_.reseed(seed);
    count_ = 0;
    time_ = 0.0;
    steps_ = 0;
    accumulator_ = 0.0;
    emission_ = {};
    trail_.restart();
    if (!info_->emits) spawn(capacity_);
}

void System::step(double dt, net::ThreadPool* pool) {
    if (!(dt > 0.0)) return;  // also NaN
    accumulator_ += std::min(dt, kFixedStep * (kMaxStepsPerCall + 1));
    // The small slack makes 144 frames of 1/144 s exactly 120 steps of 1/60 s.
    constexpr double kSlack = 1e-9;
    int steps = 0;
    while (accumulator_ >= kFixedStep - kSlack && steps < kMaxStepsPerCall) {
        step_fixed(pool);
        accumulator_ -= kFixedStep;
        ++steps;
    }
    accumulator_ = std::clamp(accumulator_, 0.0, kFixedStep);
}

void System::step_fixed(net::ThreadPool* pool) {
    emit();
    if (info_->trails) trail_.tick(steps_);
    const size_t num_chunks = (count_ + chunk_owners_ - 1) / chunk_owners_;
    if (num_chunks > 0) {
        const size_t threads = pool && num_chunks > 1 ? pool->size() : 1;
        ensure_threads(threads);
        // Out of cache, each chunk prefetches the next one's columns while its network computes.
        const size_t bytes = count_ * per_owner_ * (kCols + state_.size()) * sizeof(float);
        const bool stream = net::streams_from_memory(bytes);
        if (threads > 1) {
            // Runs of neighbouring chunks per task (about 4 tasks a thread): few task hand-outs,
            // and each thread streams through contiguous memory.
            const size_t per_task = std::max<size_t>(1, num_chunks / (4 * threads));
            const size_t tasks = (num_chunks + per_task - 1) / per_task;
            pool->run(tasks, [&](size_t task, size_t thread) {
                const size_t end = std::min(num_chunks, (task + 1) * per_task);
                for (size_t c = task * per_task; c < end; ++c) update_chunk(c, thread, stream && c + 1 < end);
            });
        } else {
            for (size_t c = 0; c < num_chunks; ++c) update_chunk(c, 0, stream && c + 1 < num_chunks);
        }
        resolve_deaths(num_chunks);
    }
    trail_.advance();
    ++steps_;
    time_ = static_cast<double>(steps_) * kFixedStep;
}

size_t EmissionClock::due(const EffectSettings& s, double time) {
    size_t want = 0;
    if (s.burst_count > 0 && time >= next_burst - 1e-9) {
        want += s.burst_count;
        next_burst = s.burst_interval > 0.0f ? next_burst + s.burst_interval : std::numeric_limits<double>::infinity();
    }
    accumulator += static_cast<double>(s.emission_rate) * kFixedStep;
    const double whole = std::floor(accumulator + 1e-9);
    accumulator = std::max(0.0, accumulator - whole);
    return want + static_cast<size_t>(whole);
}

void System::emit() {
    if (!info_->emits) return;
    const size_t want = emission_.due(effect_.settings, time_);
    spawn(std::min(want, capacity_ - count_));  // beyond the cap is dropped, not banked
}

void System::spawn(size_t n) {
    for (size_t i = 0; i < n; ++i) init_owner(count_++);
}

void System::init_owner(size_t o) {
    const EffectSettings& s = effect_.settings;
    const size_t E = per_owner_, e0 = o * E;
    age_[o] = 0.0f;
    ttl_[o] = static_cast<float>(rng_.uniform(s.ttl_min, s.ttl_max));
    const float rnd = static_cast<float>(rng_.uniform(-1.0, 1.0));
    for (size_t e = e0; e < e0 + E; ++e) {
        for (Col c : {Vx, Vy, Vz, R, G, B}) cols_[c][e] = 0.0f;
        cols_[Size][e] = s.particle_size;
        cols_[Alpha][e] = 1.0f;
        cols_[Rnd][e] = rnd;
        for (auto& st : state_) st[e] = 0.0f;
    }
    place_owner(effect_.cls, s, rng_, {col(Px) + e0, col(Py) + e0, col(Pz) + e0, col(Vy) + e0, E});
    if (info_->trails) trail_.born(o);
}

void System::resolve_deaths(size_t num_chunks) {
    const size_t C = chunk_owners_;
    if (!info_->emits) {  // reborn in place (beams), in index order
        for (size_t c = 0; c < num_chunks; ++c)
            for (uint32_t k = 0; k < dead_[c]; ++k) init_owner(dead_list_[c * C + k]);
        return;
    }
    // Swap-with-last, the dead in descending index order: every owner above the one removed is
    // alive by then, so the last owner moved into the hole is always a live one. O(dead).
    for (size_t c = num_chunks; c-- > 0;)
        for (uint32_t k = dead_[c]; k-- > 0;) {
            const size_t o = dead_list_[c * C + k];
            --count_;
            if (o != count_) move_owner(count_, o);
        }
}

void System::move_owner(size_t from, size_t to) {
    const size_t E = per_owner_;
    // Plain loops: E is 1 for particles, where a call to memcpy per column would cost more.
    for (auto& c : cols_)
        for (size_t k = 0; k < E; ++k) c[to * E + k] = c[from * E + k];
    for (auto& c : state_)
        for (size_t k = 0; k < E; ++k) c[to * E + k] = c[from * E + k];
    age_[to] = age_[from];
    ttl_[to] = ttl_[from];
    if (info_->trails) trail_.move_owner(from, to);
}

void System::prefill() {
    const EffectSettings& s = effect_.settings;
    if (!info_->emits) {  // all born already: random ages
        for (size_t o = 0; o < count_; ++o)
            age_[o] = static_cast<float>(rng_.uniform() * ttl_[o]);
        return;
    }
    const double mean_ttl = 0.5 * (static_cast<double>(s.ttl_min) + s.ttl_max);
    const size_t target = std::min<size_t>(
        capacity_, static_cast<size_t>(std::llround(static_cast<double>(s.emission_rate) * mean_ttl)));
    while (count_ < target) {
        const size_t o = count_++;
        init_owner(o);
        age_[o] = static_cast<float>(rng_.uniform() * ttl_[o]);
    }
}

void System::set_position(Vec3 p, bool carry_particles) {
    const Vec3 d = p - position_;
    position_ = p;
    if (carry_particles) return;
    const size_t n = element_count();
    for (size_t e = 0; e < n; ++e) {
        cols_[Px][e] -= d.x;
        cols_[Py][e] -= d.y;
        cols_[Pz][e] -= d.z;
    }
    if (info_->trails) trail_.shift(d, count_);
}

void step_systems(std::span<System* const> systems, double dt, net::ThreadPool* pool) {
    if (pool && pool->size() > 1 && systems.size() >= pool->size()) {
        pool->run(systems.size(), [&](size_t i, size_t) { systems[i]->step(dt, nullptr); });
        return;
    }
    for (System* s : systems) s->step(dt, pool);
}

}  // namespace neatfx::fx
