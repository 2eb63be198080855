// The seeded generator behind every random choice: xoshiro256** (Blackman and Vigna 2018) seeded
// through splitmix64, with our own distributions, since <random>'s differ between libraries.
#pragma once

#include <cmath>
#include <cstdint>

namespace neatfx {

struct Rng {
    uint64_t s[4];

    /// Seeds the four state words from one 64-bit seed with splitmix64 (any seed is fine, 0 too).
    explicit Rng(uint64_t seed = 0x9E3779B97F4A7C15ull) { reseed(seed); }

    void reseed(uint64_t seed) {
        for (auto& word : s) {
            seed += 0x9E3779B97F4A7C15ull;
            uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            word = z ^ (z >> 31);
        }
    }

    /// Next raw 64-bit value.
    uint64_t next() {
        const uint64_t result = rotl(s[1] * 5, 7) * 9;
        const uint64_t t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = rotl(s[3], 45);
        return result;
    }

    /// Uniform double in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    /// Uniform double in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    /// Uniform integer in [0, n); n must be > 0. Lemire's multiply-shift (bias < 2^-64 * n).
    uint64_t below(uint64_t n) {
        __extension__ using u128 = unsigned __int128;
        return static_cast<uint64_t>((static_cast<u128>(next()) * n) >> 64);
    }

    /// True with probability p (p <= 0 never, p >= 1 always).
    bool chance(double p) { return uniform() < p; }

    /// Standard normal sample (Box-Muller; one of the pair is dropped to keep the state simple).
    double normal() {
        double u1 = uniform();
        const double u2 = uniform();
        if (u1 < 1e-300) u1 = 1e-300;
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

    /// A child generator whose stream is independent of this one (for per-system generators).
    Rng split() { return Rng(next() ^ 0xD1B54A32D192ED03ull); }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
};

}  // namespace neatfx
