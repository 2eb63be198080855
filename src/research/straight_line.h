// The yardstick of the batched evaluator: the small bench genome's network (bench/genomes/
// small.json, 4 inputs, 4 hidden and 6 output nodes, 20 edges) written by hand as straight-line
// SIMD code, every value in a register, the same operations as net/'s evaluators (so bit for bit
// their results). `neatfx bench net` and `bench sim` time net::BatchedNetwork against it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "net/batch_io.h"
#include "net/program.h"
#include "net/thread_pool.h"

namespace neatfx::research {

class StraightLineSmall {
public:
    /// The weights and activations of `p` if it has the small bench genome's topology (its
    /// hidden nodes tanh or sine, its outputs tanh), else nullopt with the reason in `why`.
    static std::optional<StraightLineSmall> from(const net::Program& p, std::string* why = nullptr);

    /// Writes the 6 outputs of particles [0, count) of `io` (4 inputs, no state). With a pool,
    /// runs of 4096 particles are spread over its threads.
    void evaluate(const net::BatchIO& io, size_t count, net::ThreadPool* pool = nullptr) const;

    static constexpr size_t kEdges = 20;

private:
    std::array<float, kEdges> w_{};  ///< in the order the hand-written code reads them
    bool sine_ = false;              ///< hidden nodes are sine (else tanh)
};

}  // namespace neatfx::research
