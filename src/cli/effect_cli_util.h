// Helpers shared by the effect-file subcommands (random, mutate, cross, validate, info).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <random>

#include "io/effect_file.h"

namespace neatfx::cli {

/// The seed to use: the given one, else a fresh one from std::random_device (printed by the
/// caller so the run can be repeated with --seed).
inline uint64_t seed_or_fresh(const std::optional<uint64_t>& seed) {
    if (seed) return *seed;
    std::random_device rd;
    return (uint64_t{rd()} << 32) ^ rd();
}

/// Saves `file` to `out` and prints "wrote OUT (seed N, id ID)"; on failure prints the error to
/// stderr. Returns the exit code (0 or 1).
inline int save_and_report(const std::string& out, const evo::EffectAsset& file, uint64_t seed) {
    try {
        io::save_effect(out, file);
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx: %s\n", e.what());
        return 1;
    }
    std::printf("wrote %s (seed %llu, id %s, generation %llu)\n", out.c_str(),
                static_cast<unsigned long long>(seed), file.lineage.id.c_str(),
                static_cast<unsigned long long>(file.lineage.generation));
    return 0;
}

}  // namespace neatfx::cli
