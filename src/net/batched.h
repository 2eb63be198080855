// The batched evaluator: one Program over many particles at once, lanes = particles.
//
// Structure of arrays in and out (net/batch_io.h). Particles are cut into blocks of
// block_lanes() lanes (128-1024, sized so a block's value columns stay near L1); per block, per
// node in program order, the node's weighted sources are summed over the block and its
// activation applied (Google Highway SIMD, the best target of the CPU chosen at run time by
// HWY_DYNAMIC_DISPATCH; sin/cos/exp from hwy/contrib/math). The per-lane operations are
// exactly the reference evaluator's (net/reference.h): same summation order, no fused
// multiply-add, the same activation code, so results agree bit for bit with it (up to the sign
// of a zero sum) and do not depend on the block size or the thread count. Blocks run on an
// optional ThreadPool; each pool thread owns scratch columns allocated once and then reused,
// so steady-state evaluation allocates nothing.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "hwy/aligned_allocator.h"
#include "net/batch_io.h"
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
    /// Allocates only the first time a pool with more threads than before is used.
    void evaluate(const BatchIO& io, size_t count, ThreadPool* pool = nullptr);

private:
    struct Scratch {
        hwy::AlignedFreeUniquePtr<float[]> data;  ///< computed, ones, tail in/state/out columns
        std::vector<float*> cols;                 ///< per dense index: this block's column
    };
    void make_scratch(Scratch& s) const;
    void run_block(Scratch& s, const BatchIO& io, size_t offset, size_t lanes) const;

    Program program_;
    size_t block_ = 512;
    size_t chunk_ = 64;
    std::vector<Scratch> scratch_;  ///< one per pool thread
};

/// Convenience: builds a BatchedNetwork and evaluates once (allocates; for tests and tools).
void batched_evaluate(const Program& program, const BatchIO& io, size_t count,
                      ThreadPool* pool = nullptr);

}  // namespace neatfx::net
