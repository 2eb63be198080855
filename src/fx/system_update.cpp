// The per-chunk pass of one internal step: network inputs, one batched evaluation, bounded
// outputs, integration (P += S*V*T), ages, trail drops. Chunks hold whole owners and are
// independent, so any thread may run any chunk with the same result. The column loops are the
// SIMD kernels of fx/kernels.h (f = tanh); the class's distance input and move are its class
// file's, reached once per chunk through fx/effect_class.cpp.
#include <algorithm>
#include <array>

#include "fx/class_step.h"
#include "fx/system.h"
#include "fx/kernels.h"
#include "fx/system_scratch.h"

namespace neatfx::fx {

void System::update_chunk(size_t chunk, size_t thread, bool prefetch_next) {
    const EffectSettings& s = effect_.settings;
    const size_t E = per_owner_;
    const size_t o0 = chunk * chunk_owners_, o1 = std::min(count_, o0 + chunk_owners_);
    const size_t e0 = o0 * E, n = (o1 - o0) * E;
    ThreadScratch& sc = *scratch_[thread];

    float* __restrict px = col(Px) + e0;
    float* __restrict py = col(Py) + e0;
    float* __restrict pz = col(Pz) + e0;
    float* __restrict vx = col(Vx) + e0;
    float* __restrict vy = col(Vy) + e0;
    float* __restrict vz = col(Vz) + e0;
    float* __restrict cr = col(R) + e0;
    float* __restrict cg = col(G) + e0;
    float* __restrict cb = col(B) + e0;
    const ChunkColumns cc{px, py, pz, vx, vy, vz, n, E};

    const float* life = life_fractions(o0, n, sc);

    // --- inputs, bound to columns by the layout (fx/layout.h): positions are read in place;
    // the distance, age and time inputs are computed into scratch columns ---
    float* dist = nullptr;
    auto distance = [&]() -> const float* {
        if (dist) return dist;
        dist = sc.cols[0].data();
        chunk_distance(effect_.cls, s, cc, dist);
        return dist;
    };
    std::array<const float*, kInputCount> in{};
    size_t ni = 0;
    for (const Input port : layout_.inputs) {
        switch (port) {
            case Input::Px: in[ni++] = px; break;
            case Input::Py: in[ni++] = py; break;
            case Input::Pz: in[ni++] = pz; break;
            case Input::Dc:
            case Input::Dt: in[ni++] = distance(); break;
            case Input::Age: in[ni++] = life; break;
            case Input::Rnd: in[ni++] = col(Rnd) + e0; break;
            case Input::T: {
                float* t = sc.cols[2].data();
                std::fill(t, t + n, time_input(effect_.settings, time_));
                in[ni++] = t;
                break;
            }
        }
    }

    std::array<float*, kOutputCount> out{};
    size_t no = 0;
    for (const Output port : layout_.outputs) {
        switch (port) {
            case Output::Vx:
            case Output::Vr:
            case Output::Vs: out[no++] = vx; break;  // the frame's first velocity, x in storage
            case Output::Vy:
            case Output::Va: out[no++] = vy; break;
            case Output::Vz:
            case Output::Vt: out[no++] = vz; break;
            case Output::R: out[no++] = cr; break;
            case Output::G: out[no++] = cg; break;
            case Output::B: out[no++] = cb; break;
            case Output::Size: out[no++] = col(Size) + e0; break;
            case Output::A: out[no++] = col(Alpha) + e0; break;
        }
    }
    for (size_t k = 0; k < state_.size(); ++k) sc.state[k] = state_[k].data() + e0;

    // The next chunk's columns, fetched while the network computes (its owners' ages and lives
    // too where they are as long as the elements, and where a trail drop writes).
    sc.next.clear();
    size_t next_lanes = 0;
    if (prefetch_next) {
        const size_t q0 = o1 * E;
        next_lanes = (std::min(count_, o1 + chunk_owners_) - o1) * E;
        for (auto& c : cols_) sc.next.push_back(c.data() + q0);
        for (auto& c : state_) sc.next.push_back(c.data() + q0);
        if (E == 1) {
            sc.next.push_back(age_.data() + o1);
            sc.next.push_back(ttl_.data() + o1);
        }
        if (trail_.dropping()) trail_.drop_columns(o1, sc.next);
    }
    const net::BatchIO io{std::span<const float* const>(in.data(), ni),
                          std::span<float* const>(out.data(), no),
                          std::span<float* const>(sc.state.data(), sc.state.size()),
                          std::span<const float* const>(sc.next.data(), sc.next.size()), next_lanes};
    nets_[thread]->evaluate(io, n, nullptr);

    // --- bounded outputs and P += S*V*T, gravity, the look and the life curves ---
    const float st = static_cast<float>(static_cast<double>(s.speed_scale) * kFixedStep);
    chunk_move(effect_.cls, s, cc, {st, gravity_ages(o0, n, sc), squash_});
    kernels::look(cr, cg, cb, col(Size) + e0, col(Alpha) + e0, life, look_, n);

    // --- ages; the chunk's dead owners are listed in index order for resolve_deaths ---
    const float T = static_cast<float>(kFixedStep);
    dead_[chunk] = static_cast<uint32_t>(kernels::age(age_.data() + o0, ttl_.data() + o0, T,
                                                      static_cast<uint32_t>(o0),
                                                      dead_list_.data() + o0, o1 - o0));

    // --- trail drop: the chunk's columns (after this step's move) into the ring's head row ---
    // Before the death pass, so a particle dying now leaves its last point in a row nobody reads.
    if (trail_.dropping())
        trail_.drop(o0, {px, py, pz, cr, cg, cb, col(Size) + e0, col(Alpha) + e0}, n);
}

const float* System::life_fractions(size_t o0, size_t n, ThreadScratch& sc) const {
    // The owners' life fractions (age / ttl) per element, once per chunk for the Age input and
    // the curves; nullptr when neither reads them.
    if (!look_.curves && !layout_.has(Input::Age)) return nullptr;
    float* life = sc.cols[1].data();
    const size_t E = per_owner_;
    if (E == 1) {
        kernels::life_fraction(age_.data() + o0, ttl_.data() + o0, life, n);
    } else {
        for (size_t o = o0, i = 0; i < n; ++o) {
            const float f = age_[o] / ttl_[o];
            for (size_t k = 0; k < E; ++k) life[i++] = f;
        }
    }
    return life;
}

const float* System::gravity_ages(size_t o0, size_t n, ThreadScratch& sc) const {
    // The owners' ages per element for gravity (V.y -= g * age); nullptr without gravity.
    if (effect_.settings.gravity == 0.0f) return nullptr;
    const size_t E = per_owner_;
    if (E == 1) return age_.data() + o0;
    float* age = sc.cols[3].data();
    for (size_t o = o0, i = 0; i < n; ++o)
        for (size_t k = 0; k < E; ++k) age[i++] = age_[o];
    return age;
}

}  // namespace neatfx::fx
