// The batched evaluator: one Program over many particles at once (blocks of 128-1024 lanes,
// Highway SIMD chosen at run time, blocks on an optional ThreadPool), bit for bit the reference
// evaluator's results; allocates nothing in steady state (docs/architecture.md, "Evaluators").
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "hwy/aligned_allocator.h"
#include "net/batch_io.h"
#include "net/batched_fetch.h"
#include "net/program.h"
#include "net/thread_pool.h"

namespace neatfx::net {

class BatchedNetwork {
public:
    explicit BatchedNetwork(Program program);

    const Program& program() const { return program_; }

    /// Lanes per block: a multiple of the SIMD chunk (4 vectors), 128..1024.
    size_t block_lanes() const { return block_; }

    /// Activates particles [0, count) of `io` (see BatchIO for the column contracts). With a
    /// pool, blocks are spread over its threads; the result is the same for any thread count.
    /// Columns out of cache are prefetched a block ahead; io.prefetch during the last block.
    /// Allocates only the first time a pool with more threads than before is used.
    void evaluate(const BatchIO& io, size_t count, ThreadPool* pool = nullptr);

private:
    struct Scratch {
        hwy::AlignedFreeUniquePtr<float[]> data;  ///< computed, ones, tail in/state/out columns
        std::vector<float*> cols;                 ///< per dense index: this block's column
        std::vector<const float*> fetch;          ///< the next block's io columns
    };
    void make_scratch(Scratch& s) const;
    Fetch next_block(Scratch& s, const BatchIO& io, size_t offset) const;
    void run_block(Scratch& s, const BatchIO& io, size_t offset, size_t lanes,
                   const Fetch& fetch) const;

    Program program_;
    /// Per program node: its sum is proved finite and within its activation's input clamp, so
    /// the kernel leaves the clamp out (the same result bit for bit; net/batched.cpp).
    std::vector<uint8_t> in_range_;
    size_t block_ = 512;
    size_t chunk_ = 64;
    std::vector<Scratch> scratch_;  ///< one per pool thread
};

/// True when columns of `bytes` in all are beyond the caches, so that prefetching the next work
/// while computing pays (the evaluator's own rule for its blocks).
bool streams_from_memory(size_t bytes);

/// Convenience: builds a BatchedNetwork and evaluates once (allocates; for tests and tools).
void batched_evaluate(const Program& program, const BatchIO& io, size_t count,
                      ThreadPool* pool = nullptr);

}  // namespace neatfx::net
