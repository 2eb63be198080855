// The per-chunk pass of one internal step: network inputs, one batched evaluation, bounded
// outputs, integration (P += S*V*T), ages, trail drops. Chunks hold whole owners and are
// independent, so any thread may run any chunk with the same result. The column loops are the
// SIMD kernels of fx/kernels.h (f = tanh); the plane's centre distance is a plain loop
// (built with -fno-math-errno so its sqrt vectorises).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "fx/system.h"
#include "fx/kernels.h"
#include "fx/system_scratch.h"

namespace neatfx::fx {

void System::update_chunk(size_t chunk, size_t thread) {
    const EffectSettings& s = effect_.settings;
    const EffectClass cls = effect_.cls;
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

    const float* life = life_fractions(o0, n, sc);

    // --- inputs, bound to columns by the layout (fx/layout.h): positions are read in place;
    // the distance, age and time inputs are computed into scratch columns ---
    float* dist = nullptr;
    auto distance = [&]() -> const float* {
        if (dist) return dist;
        dist = sc.cols[0].data();
        if (cls == EffectClass::Plane) {
            for (size_t q = 0; q < n; q += 4) {  // distance to the quad's centre (same y)
                const float cx = ((px[q] + px[q + 1]) + (px[q + 2] + px[q + 3])) * 0.25f;
                const float cz = ((pz[q] + pz[q + 1]) + (pz[q + 2] + pz[q + 3])) * 0.25f;
                for (size_t k = q; k < q + 4; ++k) {
                    const float dx = px[k] - cx, dz = pz[k] - cz;
                    dist[k] = std::sqrt(dx * dx + dz * dz);
                }
            }
        } else {  // Dc: distance to the system centre; Dt: distance to the beam target
            const Vec3 t = cls == EffectClass::Beam ? s.beam_target : Vec3{};
            kernels::distance3(px, py, pz, t.x, t.y, t.z, dist, n);
        }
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

    const net::BatchIO io{std::span<const float* const>(in.data(), ni),
                          std::span<float* const>(out.data(), no),
                          std::span<float* const>(sc.state.data(), sc.state.size())};
    nets_[thread]->evaluate(io, n, nullptr);

    // --- bounded outputs and P += S*V*T, gravity, the look and the life curves ---
    const float st = static_cast<float>(static_cast<double>(s.speed_scale) * kFixedStep);
    const float* age = gravity_ages(o0, n, sc);
    if (cls == EffectClass::Plane) {
        // The fixed y velocity: every corner adds the same float to the same y, so the four
        // corners of a quad keep exactly equal y (coplanar) for ever, unless the network lifts
        // each corner itself (output_rise: warped quads). The frame is in the quads' plane.
        const float move = s.velocity_frame == VelocityFrame::Cartesian ? st : 0.0f;
        kernels::velocity(vx, px, s.max_speed, move, squash_, n);
        kernels::velocity(vz, pz, s.max_speed, move, squash_, n);
        const float dy = st * s.rise_speed;
        if (layout_.has(Output::Vy)) {
            kernels::velocity(vy, py, s.max_speed, st, squash_, n);
            for (size_t i = 0; i < n; ++i) vy[i] += s.rise_speed;
        }
        for (size_t i = 0; i < n; ++i) py[i] += dy;
        if (s.velocity_frame != VelocityFrame::Cartesian)
            kernels::frame(vx, vy, vz, px, py, pz, velocity_frame(), st, n);
        if (age) kernels::gravity(vy, py, age, s.gravity, st, n);
    } else if (s.velocity_frame == VelocityFrame::Cartesian) {
        kernels::motion(vx, vy, vz, px, py, pz, age, s.max_speed, st, age ? s.gravity : 0.0f, squash_, n);
    } else {
        // Bounded first (a step of 0), then turned into x, y, z and moved.
        kernels::velocity(vx, px, s.max_speed, 0.0f, squash_, n);
        kernels::velocity(vy, py, s.max_speed, 0.0f, squash_, n);
        kernels::velocity(vz, pz, s.max_speed, 0.0f, squash_, n);
        kernels::frame(vx, vy, vz, px, py, pz, velocity_frame(), st, n);
        if (age) kernels::gravity(vy, py, age, s.gravity, st, n);
    }
    kernels::look(cr, cg, cb, col(Size) + e0, col(Alpha) + e0, life, look_, n);
    if (cls == EffectClass::Beam && s.beam_pin_ends) {
        for (size_t b = 0; b < n; b += E) {
            const size_t last = b + E - 1;
            px[b] = py[b] = pz[b] = vx[b] = vy[b] = vz[b] = 0.0f;
            px[last] = s.beam_target.x;
            py[last] = s.beam_target.y;
            pz[last] = s.beam_target.z;
            vx[last] = vy[last] = vz[last] = 0.0f;
        }
    }

    // --- ages; the chunk's dead owners are listed in index order for resolve_deaths ---
    const float T = static_cast<float>(kFixedStep);
    dead_[chunk] = static_cast<uint32_t>(kernels::age(age_.data() + o0, ttl_.data() + o0, T,
                                                      static_cast<uint32_t>(o0),
                                                      dead_list_.data() + o0, o1 - o0));

    // --- trail drop: the chunk's columns (after this step's move) into the ring's head row ---
    // Before the death pass, so a particle dying now leaves its last point in a row nobody reads.
    if (trail_drop_now_) {
        const size_t row = trail_head_ * capacity_ + o0;
        const size_t bytes = n * sizeof(float);
        std::memcpy(trail_[TX].data() + row, px, bytes);
        std::memcpy(trail_[TY].data() + row, py, bytes);
        std::memcpy(trail_[TZ].data() + row, pz, bytes);
        std::memcpy(trail_[TR].data() + row, cr, bytes);
        std::memcpy(trail_[TG].data() + row, cg, bytes);
        std::memcpy(trail_[TB].data() + row, cb, bytes);
        std::memcpy(trail_[TAlpha].data() + row, col(Alpha) + e0, bytes);
        const float* sz = col(Size) + e0;
        float* tsz = trail_[TSize].data() + row;
        for (size_t i = 0; i < n; ++i) tsz[i] = sz[i] * s.trail_size;
    }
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

kernels::Frame System::velocity_frame() const {
    // (first, along, around) -> x, y, z: first is out from the axis (cylinder) or the centre
    // (sphere); the axis is vertical, or a beam's direction to its target (read every step:
    // a game may move the target).
    const EffectSettings& s = effect_.settings;
    Vec3 axis{0.0f, 1.0f, 0.0f};
    if (effect_.cls == EffectClass::Beam) {
        const float len = length(s.beam_target);
        if (len > 1e-6f) axis = s.beam_target * (1.0f / len);
    }
    const Vec3 fallback = std::fabs(axis.y) < 0.9f ? cross(axis, Vec3{0, 1, 0}) : Vec3{1, 0, 0};
    kernels::Frame f{{axis.x, axis.y, axis.z}, {fallback.x, fallback.y, fallback.z}};
    f.plane = effect_.cls == EffectClass::Plane;
    f.sphere = s.velocity_frame == VelocityFrame::Sphere && !f.plane;
    return f;
}

}  // namespace neatfx::fx
