// `neatfx bench serve`: the gallery server under readers and publishers (server/load.h): errors,
// how many published effects read back byte-identical, p50/p99 latency per request kind.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "gallery/repository.h"
#include "server/load.h"

namespace neatfx::cli {

namespace {

struct BenchServeOptions {
    server::LoadOptions load;
    bool json = false;
};

nlohmann::json latency_json(const server::Latency& l) {
    return {{"count", l.count}, {"p50_ms", l.p50_ms}, {"p99_ms", l.p99_ms}, {"max_ms", l.max_ms}};
}

int run_bench_serve(const BenchServeOptions& o) {
    server::LoadReport r;
    try {
        r = server::run_load(o.load);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neatfx bench serve: %s\n", e.what());
        return 1;
    }
    const std::string db = o.load.db.empty() ? "sqlite (temporary file)" : o.load.db.substr(0, o.load.db.find(':'));
    if (o.json) {
        nlohmann::json j{{"db", db},
                         {"readers", o.load.readers},
                         {"reader_loops", o.load.reader_loops},
                         {"publishers", o.load.publishers},
                         {"server_threads", r.server_threads},
                         {"seconds", r.seconds},
                         {"errors", r.errors},
                         {"error_samples", r.error_samples},
                         {"published", r.published},
                         {"slow_publishes", r.slow_publishes},
                         {"stored", r.stored},
                         {"identical", r.identical},
                         {"mismatched_reads", r.mismatched_reads},
                         {"list", latency_json(r.list)},
                         {"file", latency_json(r.file)},
                         {"publish", latency_json(r.publish)}};
        std::printf("%s\n", j.dump().c_str());
    } else {
        std::printf("bench serve: %s, %d readers on %d event loops, %d publishers, %d server threads, %.1f s\n", db.c_str(),
                    o.load.readers, o.load.reader_loops, o.load.publishers, r.server_threads, r.seconds);
        const auto row = [](const char* name, const server::Latency& l) {
            std::printf("  %-8s %8lld requests  p50 %7.2f ms  p99 %7.2f ms  max %7.2f ms\n", name,
                        static_cast<long long>(l.count), l.p50_ms, l.p99_ms, l.max_ms);
        };
        row("list", r.list);
        row("file", r.file);
        row("publish", r.publish);
        std::printf("  errors %lld; published %lld (%lld after more than %.0f s, stored %lld), read back byte-identical %lld; mismatched reads %lld\n",
                    static_cast<long long>(r.errors), static_cast<long long>(r.published),
                    static_cast<long long>(r.slow_publishes), o.load.slow_publish_ms / 1000.0, static_cast<long long>(r.stored),
                    static_cast<long long>(r.identical), static_cast<long long>(r.mismatched_reads));
        for (const auto& s : r.error_samples) std::printf("  error: %s\n", s.c_str());
    }
    return r.errors == 0 && r.identical == r.published && r.mismatched_reads == 0 ? 0 : 1;
}

}  // namespace

void register_bench_serve(CLI::App& bench) {
    auto o = std::make_shared<BenchServeOptions>();
    auto* cmd = bench.add_subcommand("serve", "The gallery server under concurrent readers and publishers (loopback)");
    cmd->add_option("--db", o->load.db, "sqlite:PATH or postgresql://... (default: SQLite in a temporary folder)");
    cmd->add_option("--readers", o->load.readers, "Readers (list and file), each on its own connection")->capture_default_str()->check(CLI::Range(1, 2000));
    cmd->add_option("--reader-loops", o->load.reader_loops, "Threads that drive the readers' connections (event loops)")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    cmd->add_option("--publishers", o->load.publishers, "Publisher threads")->capture_default_str()->check(CLI::Range(1, 500));
    cmd->add_option("--seconds", o->load.seconds, "Duration")->capture_default_str()->check(CLI::Range(0.1, 3600.0));
    cmd->add_option("--threads", o->load.threads, "Server HTTP threads (0: one per client and 8 more)")->capture_default_str();
    cmd->add_option("--seed", o->load.seed, "Seed of the effects and the readers' picks")->capture_default_str();
    cmd->add_flag("--json", o->json, "One JSON object");
    cmd->callback([o] { throw CLI::RuntimeError(run_bench_serve(*o)); });
}

}  // namespace neatfx::cli
