// The evolvability benchmark's targets: eight effects a designer might aim at, across the four
// classes (campfire, vortex, burst, fountain, rain, lightning, rippling plane, spiral trail),
// built by hand-wiring networks. Frozen as files in bench/targets/ (`neatfx bench evolve
// --write-targets DIR` writes them from this code); the benchmark reads the files.
#pragma once

#include <string>
#include <vector>

#include "evo/asset.h"

namespace neatfx::research {

struct Target {
    std::string name;        ///< "campfire", ...: the file is bench/targets/NAME.neatfx
    evo::EffectAsset asset;
};

/// The eight targets as built here.
std::vector<Target> build_targets();

}  // namespace neatfx::research
