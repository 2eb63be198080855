// The hand-written straight-line SIMD form of the small bench genome (research/straight_line.h),
// once per Highway target, chosen at run time; and the check that a program has its topology.
// Groups of vectors live in arrays: fixed-size vector targets only (x86, NEON; not SVE or RVV).
#include "research/straight_line.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "research/straight_line.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "net/activation-inl.h"



HWY_BEFORE_NAMESPACE();
namespace neatfx::research::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using neat::Activation;

/// Vectors per group: 8 was the fastest of 1, 2, 4 and 8 on AVX-512 (Zen 5), 4 close behind;
/// one vector at a time is latency-bound (each output waits on four activations in a chain).
constexpr size_t kGroup = 8;

/// K vectors of particles from lane i: inputs to outputs with every value in a register (or
/// its spill slot), each node computed for the K vectors together so their chains overlap. Each
/// sum is the program's (w0 * s0) + (w1 * s1) in its canonical edge order.
template <Activation H, size_t K, class D>
HWY_INLINE void Particles(D d, const float* HWY_RESTRICT w, const float* const* in,
                          float* const* out, size_t i) {
    using V = hn::Vec<D>;
    const size_t N = hn::Lanes(d);
    const auto node = [&](auto act, const V* a, const V* b, int k, V* to) {
        const V wa = hn::Set(d, w[k]), wb = hn::Set(d, w[k + 1]);
        for (size_t j = 0; j < K; ++j) to[j] = act(hn::Add(hn::Mul(a[j], wa), hn::Mul(b[j], wb)));
    };
    const auto hidden = [&](V x) { return net::HWY_NAMESPACE::ActivateT<H>(d, x); };
    const auto output = [&](V x) { return net::HWY_NAMESPACE::ActivateT<Activation::Tanh>(d, x); };
    V x0[K], x1[K], x2[K], x3[K], h0[K], h1[K], h2[K], h3[K], o[K];
    for (size_t j = 0; j < K; ++j) {
        x0[j] = hn::LoadU(d, in[0] + i + j * N);
        x1[j] = hn::LoadU(d, in[1] + i + j * N);
        x2[j] = hn::LoadU(d, in[2] + i + j * N);
        x3[j] = hn::LoadU(d, in[3] + i + j * N);
    }
    node(hidden, x0, x1, 0, h0);
    node(hidden, x0, x2, 2, h1);
    node(hidden, x3, h1, 4, h2);
    node(hidden, h0, h2, 6, h3);
    const auto store = [&](int c) {
        for (size_t j = 0; j < K; ++j) hn::StoreU(o[j], d, out[c] + i + j * N);
    };
    node(output, h0, h1, 8, o), store(0);
    node(output, h1, h3, 10, o), store(1);
    node(output, h0, h2, 12, o), store(2);
    node(output, h1, h2, 14, o), store(3);
    node(output, x1, h0, 16, o), store(4);
    node(output, h0, h1, 18, o), store(5);
}

template <Activation H>
void Run(const float* HWY_RESTRICT w, const float* const* in, float* const* out, size_t begin,
         size_t end) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    size_t i = begin;
    for (; i + kGroup * N <= end; i += kGroup * N) Particles<H, kGroup>(d, w, in, out, i);
    for (; i + N <= end; i += N) Particles<H, 1>(d, w, in, out, i);
    const hn::CappedTag<float, 1> d1;
    for (; i < end; ++i) Particles<H, 1>(d1, w, in, out, i);
}

void StraightLine(const float* w, bool sine, const float* const* in, float* const* out,
                  size_t begin, size_t end) {
    if (sine) Run<Activation::Sine>(w, in, out, begin, end);
    else Run<Activation::Tanh>(w, in, out, begin, end);
}

}  // namespace
}  // namespace neatfx::research::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace neatfx::research {

HWY_EXPORT(StraightLine);

namespace {

/// The values the hand-written code names: inputs X0..X3, hidden H0..H3 (by node id), outputs
/// O0..O5 (genome order).
enum Role : uint8_t { X0, X1, X2, X3, H0, H1, H2, H3, O0, O1, O2, O3, O4, O5, kRoles };

struct NodeSpec {
    Role node, a, b;  ///< the node and its two sources, in the program's edge order
};

/// The small genome in the order the code evaluates it; its weights are read in this order.
constexpr NodeSpec kSmall[] = {
    {H0, X0, X1}, {H1, X0, X2}, {H2, X3, H1}, {H3, H0, H2}, {O0, H0, H1},
    {O1, H1, H3}, {O2, H0, H2}, {O3, H1, H2}, {O4, X1, H0}, {O5, H0, H1},
};

}  // namespace

std::optional<StraightLineSmall> StraightLineSmall::from(const net::Program& p, std::string* why) {
    const auto fail = [&](const char* reason) -> std::optional<StraightLineSmall> {
        if (why) *why = std::string("not the small bench genome: ") + reason;
        return std::nullopt;
    };
    if (p.num_inputs != 4 || p.num_outputs != 6 || p.num_state_slots != 0 ||
        p.nodes.size() != 10 || p.num_edges() != kEdges)
        return fail("4 inputs, 6 outputs, 4 hidden nodes, 20 edges and no recurrence expected");
    std::vector<int> role(p.num_values, -1);  // per dense index
    for (uint32_t i = 0; i < 4; ++i) role[i] = X0 + static_cast<int>(i);
    for (uint32_t o = 0; o < 6; ++o) role[p.output_index[o]] = O0 + static_cast<int>(o);
    std::vector<const net::ProgramNode*> hidden;
    for (const net::ProgramNode& n : p.nodes)
        if (role[n.index] < 0) hidden.push_back(&n);
    std::sort(hidden.begin(), hidden.end(),
              [](const auto* x, const auto* y) { return x->node_id < y->node_id; });
    for (size_t h = 0; h < hidden.size(); ++h) role[hidden[h]->index] = H0 + static_cast<int>(h);

    StraightLineSmall s;
    bool first_hidden = true;
    for (size_t k = 0; k < std::size(kSmall); ++k) {
        const NodeSpec& spec = kSmall[k];
        const auto node = std::find_if(p.nodes.begin(), p.nodes.end(),
                                       [&](const net::ProgramNode& n) { return role[n.index] == spec.node; });
        if (node == p.nodes.end() || node->num_edges != 2) return fail("a node's edges differ");
        if (role[p.edge_source[node->first_edge]] != spec.a ||
            role[p.edge_source[node->first_edge + 1]] != spec.b)
            return fail("a node's sources differ");
        if (spec.node >= O0) {
            if (node->activation != neat::Activation::Tanh) return fail("outputs must be tanh");
        } else if (first_hidden) {
            if (node->activation != neat::Activation::Tanh && node->activation != neat::Activation::Sine)
                return fail("hidden nodes must be tanh or sine");
            s.sine_ = node->activation == neat::Activation::Sine;
            first_hidden = false;
        } else if (node->activation != (s.sine_ ? neat::Activation::Sine : neat::Activation::Tanh)) {
            return fail("hidden nodes must share one activation");
        }
        s.w_[2 * k] = p.edge_weight[node->first_edge];
        s.w_[2 * k + 1] = p.edge_weight[node->first_edge + 1];
    }
    return s;
}

void StraightLineSmall::evaluate(const net::BatchIO& io, size_t count, net::ThreadPool* pool) const {
    constexpr size_t kRun = 4096;
    const size_t runs = (count + kRun - 1) / kRun;
    auto run = [&](size_t r, size_t) {
        HWY_DYNAMIC_DISPATCH(StraightLine)(w_.data(), sine_, io.inputs.data(), io.outputs.data(),
                                           r * kRun, std::min(count, (r + 1) * kRun));
    };
    if (pool && runs > 1) pool->run(runs, run);
    else
        for (size_t r = 0; r < runs; ++r) run(r, 0);
}

}  // namespace neatfx::research
#endif  // HWY_ONCE
