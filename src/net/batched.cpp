// Batched evaluator: block layout, scratch, tail padding and the spreading of blocks over the
// thread pool. The per-block SIMD kernel is net/batched_simd.cpp.
#include "net/batched.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "net/activation.h"

namespace neatfx::net {

void eval_block_dispatch(const Program& p, const uint8_t* in_range, float* const* cols,
                         size_t lanes, const Fetch& fetch);                    // batched_simd.cpp
size_t chunk_lanes_dispatch();                                                 // batched_simd.cpp

namespace {

/// The largest |output| of activation `a` for any input (net/activation.h's clamps).
float output_bound(neat::Activation a) {
    using neat::Activation;
    switch (a) {
        case Activation::Tangent: return kTangentLimit;
        case Activation::Abs:
        case Activation::Identity: return kInputLimit;
        default: return 1.0f;  // the others map into [-1, 1]
    }
}

/// Per node of `p`: 1 if its weighted sum is finite and within its activation's input clamp
/// whatever the inputs, 0 if that is not proved. Inputs and state slots are unbounded; the bias
/// is 1; a computed node is bounded by its activation. The sum of |weight| x bound, in double
/// with a margin of 1e-3 for float rounding, must stay within the clamp.
std::vector<uint8_t> clamp_free_nodes(const Program& p) {
    std::vector<double> bound(p.num_values, std::numeric_limits<double>::infinity());
    if (p.has_bias) bound[p.bias_index()] = 1.0;
    std::vector<uint8_t> in_range(p.nodes.size(), 0);
    for (size_t n = 0; n < p.nodes.size(); ++n) {
        const ProgramNode& node = p.nodes[n];
        double sum = 0.0;
        for (uint32_t e = node.first_edge; e < node.first_edge + node.num_edges; ++e)
            sum += std::fabs(static_cast<double>(p.edge_weight[e])) * bound[p.edge_source[e]];
        const double limit = node.activation == neat::Activation::Tanh ? kTanhClamp : kInputLimit;
        in_range[n] = sum * (1.0 + 1e-3) <= limit ? 1 : 0;  // false for inf and NaN
        bound[node.index] = output_bound(node.activation);
    }
    return in_range;
}

/// An evaluation whose columns are larger than this streams from memory: each block then
/// prefetches the next one's columns while it computes. Below it (the columns in L2 or L3) the
/// prefetches cost more than they save: the crossover measured on Zen 5 lies between 8 and
/// 16 MiB (bench/RESULTS.md).
constexpr size_t kStreamBytes = size_t{12} << 20;

/// Largest power of two <= x (x >= 1).
size_t floor_pow2(size_t x) {
    size_t p = 1;
    while (p * 2 <= x) p *= 2;
    return p;
}

}  // namespace

BatchedNetwork::BatchedNetwork(Program program)
    : program_(std::move(program)), in_range_(clamp_free_nodes(program_)) {
    chunk_ = std::max<size_t>(chunk_lanes_dispatch(), 64);
    // One block's columns (inputs, bias, state, computed) within ~96 KiB: mostly L1, the rest
    // L2 (measured on Zen 5: a little faster than 48 KiB, less per-node loop overhead).
    const size_t columns = std::max<size_t>(program_.num_values, 1);
    block_ = std::clamp<size_t>(floor_pow2(std::max<size_t>(96 * 1024 / (4 * columns), 1)), 128,
                                1024);
    block_ = std::max(block_, chunk_);
    block_ -= block_ % chunk_;
    scratch_.resize(1);
    make_scratch(scratch_[0]);
}

void BatchedNetwork::make_scratch(Scratch& s) const {
    const Program& p = program_;
    const size_t computed = p.num_values - p.computed_begin();
    // computed columns | ones | tail inputs | tail state | tail outputs
    const size_t columns = computed + 1 + p.num_inputs + p.num_state_slots + p.num_outputs;
    s.data = hwy::AllocateAligned<float>(columns * block_);
    std::fill(s.data.get(), s.data.get() + columns * block_, 0.0f);
    std::fill(s.data.get() + computed * block_, s.data.get() + (computed + 1) * block_, 1.0f);
    s.cols.assign(p.num_values, nullptr);
    s.fetch.assign(p.num_inputs + p.num_state_slots + p.num_outputs, nullptr);
}

Fetch BatchedNetwork::next_block(Scratch& s, const BatchIO& io, size_t offset) const {
    size_t n = 0;
    for (const float* c : io.inputs) s.fetch[n++] = c + offset;
    for (const float* c : io.state) s.fetch[n++] = c + offset;
    for (const float* c : io.outputs) s.fetch[n++] = c + offset;
    return {s.fetch.data(), n, block_};
}

void BatchedNetwork::run_block(Scratch& s, const BatchIO& io, size_t offset, size_t lanes,
                               const Fetch& fetch) const {
    const Program& p = program_;
    const size_t B = block_;
    float* base = s.data.get();
    const size_t computed = p.num_values - p.computed_begin();
    float* ones = base + computed * B;
    float* tail_in = ones + B;
    float* tail_state = tail_in + p.num_inputs * B;
    float* tail_out = tail_state + p.num_state_slots * B;
    const bool full = lanes == B;

    for (size_t c = 0; c < computed; ++c) s.cols[p.computed_begin() + c] = base + c * B;
    if (p.has_bias) s.cols[p.bias_index()] = ones;
    if (full) {
        for (uint32_t i = 0; i < p.num_inputs; ++i)
            s.cols[i] = const_cast<float*>(io.inputs[i]) + offset;  // read only
        for (uint32_t k = 0; k < p.num_state_slots; ++k)
            s.cols[p.state_begin() + k] = io.state[k] + offset;
        for (uint32_t o = 0; o < p.num_outputs; ++o)
            s.cols[p.output_index[o]] = io.outputs[o] + offset;
    } else {  // the last, partial block: copy into zero-padded scratch columns
        for (uint32_t i = 0; i < p.num_inputs; ++i) {
            float* col = tail_in + i * B;
            std::memcpy(col, io.inputs[i] + offset, lanes * sizeof(float));
            std::fill(col + lanes, col + B, 0.0f);
            s.cols[i] = col;
        }
        for (uint32_t k = 0; k < p.num_state_slots; ++k) {
            float* col = tail_state + k * B;
            std::memcpy(col, io.state[k] + offset, lanes * sizeof(float));
            std::fill(col + lanes, col + B, 0.0f);
            s.cols[p.state_begin() + k] = col;
        }
        for (uint32_t o = 0; o < p.num_outputs; ++o) s.cols[p.output_index[o]] = tail_out + o * B;
    }

    eval_block_dispatch(p, in_range_.data(), s.cols.data(), B, fetch);

    // New state: the values of the state-source nodes in this activation.
    for (uint32_t k = 0; k < p.num_state_slots; ++k)
        std::memcpy(io.state[k] + offset, s.cols[p.state_source[k]], lanes * sizeof(float));
    if (!full)
        for (uint32_t o = 0; o < p.num_outputs; ++o)
            std::memcpy(io.outputs[o] + offset, tail_out + o * B, lanes * sizeof(float));
}

void BatchedNetwork::evaluate(const BatchIO& io, size_t count, ThreadPool* pool) {
    if (count == 0) return;
    const size_t B = block_;
    const size_t num_blocks = (count + B - 1) / B;
    const size_t threads = pool ? pool->size() : 1;
    while (scratch_.size() < threads) {
        scratch_.emplace_back();
        make_scratch(scratch_.back());
    }
    // A task is a run of consecutive blocks (about 8 tasks per thread): threads then rarely
    // write neighbouring blocks at the same time, which would bounce the cache lines that
    // straddle block boundaries in the output and state columns between cores.
    const size_t per_task = std::max<size_t>(1, num_blocks / (threads * 8));
    const size_t num_tasks = (num_blocks + per_task - 1) / per_task;
    const size_t io_columns = io.inputs.size() + io.outputs.size() + io.state.size();
    const bool stream = streams_from_memory(count * io_columns * sizeof(float));
    const Fetch caller{io.prefetch.data(), io.prefetch.size(), io.prefetch_lanes};
    auto task = [&](size_t t, size_t thread) {
        const size_t end = std::min(num_blocks, (t + 1) * per_task);
        for (size_t b = t * per_task; b < end; ++b) {
            const size_t offset = b * B;
            // The task's next block if it is whole and the data streams; the caller's next work
            // after the last block.
            Fetch fetch;
            if (stream && b + 1 < end && offset + 2 * B <= count)
                fetch = next_block(scratch_[thread], io, offset + B);
            else if (b + 1 == num_blocks) fetch = caller;
            run_block(scratch_[thread], io, offset, std::min(B, count - offset), fetch);
        }
    };
    if (pool && num_tasks > 1) {
        pool->run(num_tasks, task);
    } else {
        for (size_t t = 0; t < num_tasks; ++t) task(t, 0);
    }
}

bool streams_from_memory(size_t bytes) { return bytes > kStreamBytes; }

void batched_evaluate(const Program& program, const BatchIO& io, size_t count,
                      ThreadPool* pool) {
    BatchedNetwork net(program);
    net.evaluate(io, count, pool);
}

}  // namespace neatfx::net
