// Google Benchmark for the editor's autosave (iec/session_file.h), at 10, 100 and 300
// generations: copying the session, session_to_text (the whole file from scratch), the
// incremental SessionTextCache the editor uses after a click, and the atomic write (with fsync).
// Each generation is bred from one candidate of the one before, as a designer clicking along.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "iec/session.h"
#include "iec/session_file.h"
#include "io/atomic_write.h"

namespace {

using namespace neatfx;

/// A session `generations` long (cached: building 300 generations takes a moment).
const iec::Session& bench_session(int64_t generations) {
    static std::map<int64_t, iec::Session> cache;
    auto it = cache.find(generations);
    if (it != cache.end()) return it->second;
    iec::Session s(5);
    for (int64_t g = 1; g < generations; ++g) {
        s.select(static_cast<int>(g % iec::kCandidates));
        s.new_generation();
    }
    return cache.emplace(generations, std::move(s)).first->second;
}

void BM_SessionCopy(benchmark::State& state) {
    const iec::Session& s = bench_session(state.range(0));
    for (auto _ : state) {
        iec::Session copy = s;
        benchmark::DoNotOptimize(copy);
    }
}

void BM_SessionToText(benchmark::State& state) {
    const iec::Session& s = bench_session(state.range(0));
    size_t bytes = 0;
    for (auto _ : state) {
        std::string text = iec::session_to_text(s);
        bytes = text.size();
        benchmark::DoNotOptimize(text);
    }
    state.counters["bytes"] = static_cast<double>(bytes);
}

/// Autosave after a click: the selection changed, the candidates did not.
void BM_SessionTextCached(benchmark::State& state) {
    iec::Session s = bench_session(state.range(0));
    iec::SessionTextCache cache;
    cache.text(s);
    int slot = 0;
    for (auto _ : state) {
        s.select(slot++ % iec::kCandidates);
        std::string text = cache.text(s);
        benchmark::DoNotOptimize(text);
    }
}

void BM_WriteAtomic(benchmark::State& state) {
    const std::string text = iec::session_to_text(bench_session(state.range(0)));
    const auto path = std::filesystem::temp_directory_path() / "neatfx_bench_session.json";
    for (auto _ : state) {
        std::string err = io::write_file_atomic(path, text);
        if (!err.empty()) state.SkipWithError(err.c_str());
    }
    std::filesystem::remove(path);
}

}  // namespace

BENCHMARK(BM_SessionCopy)->Arg(10)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SessionToText)->Arg(10)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SessionTextCached)->Arg(10)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteAtomic)->Arg(10)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
