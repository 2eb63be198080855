// The batched evaluator's SIMD kernel, compiled per Highway target and chosen at run time: per
// node, the weighted sources summed in edge order (the reference's operations), then the
// activation, four accumulators at a time; without the input clamps where the range analysis
// (net/batched.cpp) proved them idle; a few cache lines of the next work prefetched per step.
#include <cstddef>
#include <cstdint>

#include "net/batched_fetch.h"
#include "net/program.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "net/batched_simd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "net/activation-inl.h"

HWY_BEFORE_NAMESPACE();
namespace neatfx::net::HWY_NAMESPACE {
namespace {

/// Walks the lines of the columns to prefetch a few per kernel step, across the columns line by
/// line, so every column streams at once (memory-level parallelism) under the arithmetic.
struct Prefetcher {
    const float* const* cols;
    size_t ncols, lines, per_step;
    size_t col = 0, line = 0;
    HWY_INLINE void step() {
        for (size_t k = 0; k < per_step && line < lines; ++k) {
            __builtin_prefetch(cols[col] + line * 16, 0, 3);  // 16 floats: one 64-byte line
            if (++col == ncols) {
                col = 0;
                ++line;
            }
        }
    }
};

/// Nothing to prefetch: the kernel as it is in cache.
struct NoPrefetch {
    HWY_INLINE void step() {}
};

/// One node over `lanes` lanes (a multiple of 4 vectors) with activation A; kInRange: its sum is
/// known finite and within A's input clamp (ActivateInRange); pf prefetches as it goes.
template <neat::Activation A, bool kInRange, class P>
HWY_NOINLINE void NodeLoop(const uint32_t* HWY_RESTRICT src, const float* HWY_RESTRICT w,
                           uint32_t k, float* const* HWY_RESTRICT cols, float* HWY_RESTRICT out,
                           size_t lanes, P& pf) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    const size_t N = hn::Lanes(d);
    for (size_t i = 0; i < lanes; i += 4 * N) {
        pf.step();
        V a0 = hn::Zero(d), a1 = hn::Zero(d), a2 = hn::Zero(d), a3 = hn::Zero(d);
        if (k > 0) {
            const float* s = cols[src[0]] + i;
            const V wv = hn::Set(d, w[0]);
            a0 = hn::Mul(hn::LoadU(d, s), wv);
            a1 = hn::Mul(hn::LoadU(d, s + N), wv);
            a2 = hn::Mul(hn::LoadU(d, s + 2 * N), wv);
            a3 = hn::Mul(hn::LoadU(d, s + 3 * N), wv);
        }
        for (uint32_t e = 1; e < k; ++e) {
            const float* s = cols[src[e]] + i;
            const V wv = hn::Set(d, w[e]);
            a0 = hn::Add(a0, hn::Mul(hn::LoadU(d, s), wv));
            a1 = hn::Add(a1, hn::Mul(hn::LoadU(d, s + N), wv));
            a2 = hn::Add(a2, hn::Mul(hn::LoadU(d, s + 2 * N), wv));
            a3 = hn::Add(a3, hn::Mul(hn::LoadU(d, s + 3 * N), wv));
        }
        const auto act = [&](V x) {
            if constexpr (kInRange) return ActivateInRange<A>(d, x);
            else return ActivateT<A>(d, x);
        };
        hn::StoreU(act(a0), d, out + i);
        hn::StoreU(act(a1), d, out + i + N);
        hn::StoreU(act(a2), d, out + i + 2 * N);
        hn::StoreU(act(a3), d, out + i + 3 * N);
    }
}

/// Lanes per kernel chunk (four vectors): blocks are multiples of this.
size_t ChunkLanes() { return 4 * hn::Lanes(hn::ScalableTag<float>()); }

/// Every node of `p` over one block; cols[dense index] points at the block's lane 0;
/// in_range[k]: node k's sum needs no clamp.
template <class P>
void EvalNodes(const Program& p, const uint8_t* in_range, float* const* cols, size_t lanes, P& pf) {
    using neat::Activation;
    for (size_t n = 0; n < p.nodes.size(); ++n) {
        const ProgramNode& node = p.nodes[n];
        const uint32_t* src = p.edge_source.data() + node.first_edge;
        const float* w = p.edge_weight.data() + node.first_edge;
        const uint32_t k = node.num_edges;
        float* out = cols[node.index];
        switch (node.activation) {
#define NEATFX_CASE(NAME)                                                          \
    case Activation::NAME:                                                         \
        if (in_range[n]) NodeLoop<Activation::NAME, true>(src, w, k, cols, out, lanes, pf); \
        else NodeLoop<Activation::NAME, false>(src, w, k, cols, out, lanes, pf);         \
        break;
            NEATFX_CASE(BipolarSigmoid)
            NEATFX_CASE(Tanh)
            NEATFX_CASE(Sine)
            NEATFX_CASE(Cosine)
            NEATFX_CASE(Tangent)
            NEATFX_CASE(Ramp)
            NEATFX_CASE(Step)
            NEATFX_CASE(Gaussian)
            NEATFX_CASE(Abs)
            NEATFX_CASE(Identity)
            NEATFX_CASE(Sigmoid)
#undef NEATFX_CASE
        }
    }
}

/// Evaluates one block (EvalNodes), prefetching `fetch`'s columns spread over its kernel steps.
void EvalBlock(const Program& p, const uint8_t* in_range, float* const* cols, size_t lanes,
               const Fetch& fetch) {
    const size_t steps = p.nodes.size() * (lanes / ChunkLanes());
    if (fetch.count == 0 || steps == 0) {
        NoPrefetch none;
        EvalNodes(p, in_range, cols, lanes, none);
        return;
    }
    const size_t lines = (fetch.lanes + 15) / 16;
    Prefetcher pf{fetch.cols, fetch.count, lines, (fetch.count * lines + steps - 1) / steps};
    EvalNodes(p, in_range, cols, lanes, pf);
}

}  // namespace
}  // namespace neatfx::net::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace neatfx::net {

HWY_EXPORT(EvalBlock);
HWY_EXPORT(ChunkLanes);

/// Dispatching entry points used by net/batched.cpp.
void eval_block_dispatch(const Program& p, const uint8_t* in_range, float* const* cols,
                         size_t lanes, const Fetch& fetch) {
    HWY_DYNAMIC_DISPATCH(EvalBlock)(p, in_range, cols, lanes, fetch);
}
size_t chunk_lanes_dispatch() { return HWY_DYNAMIC_DISPATCH(ChunkLanes)(); }

}  // namespace neatfx::net
#endif  // HWY_ONCE
