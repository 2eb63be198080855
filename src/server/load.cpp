// The load run (load.h): a server on a thread, publisher threads on httplib clients, the readers
// on event loops (load_readers.h), latencies per request kind, and the final byte-for-byte check.
#include "server/load.h"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "evo/variation.h"
#include "fx/effect_class.h"
#include "gallery/repository.h"
#include "io/effect_file.h"
#include "neat/random.h"
#include "server/client.h"
#include "server/load_readers.h"
#include "server/server.h"

namespace neatfx::server {

namespace {

using Clock = std::chrono::steady_clock;

Latency summarise(std::vector<double> ms) {
    Latency l;
    l.count = static_cast<int64_t>(ms.size());
    if (ms.empty()) return l;
    std::sort(ms.begin(), ms.end());
    const auto at = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<size_t>(q * static_cast<double>(ms.size())))]; };
    l.p50_ms = at(0.50);
    l.p99_ms = at(0.99);
    l.max_ms = ms.back();
    return l;
}

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// What the threads share: the effects published so far, the errors, the latencies.
struct Shared {
    std::mutex mutex;
    /// Each shared, so that a reader's pick under the mutex is a pointer copy, not a copy of the
    /// file (which held the readers back).
    std::vector<PublishedEffect> published;
    std::vector<double> publish_ms;
    int64_t errors = 0;
    int64_t slow_publishes = 0;
    std::vector<std::string> samples;

    void error(const std::string& what) {
        std::lock_guard lock(mutex);
        ++errors;
        if (samples.size() < 5) samples.push_back(what);
    }
};

std::string describe(const httplib::Result& r, const char* what, double ms) {
    char took[32];
    std::snprintf(took, sizeof took, " after %.1f ms", ms);
    return std::string(what) + ": " + (r ? "HTTP " + std::to_string(r->status) : httplib::to_string(r.error())) + took;
}

}  // namespace

LoadReport run_load(const LoadOptions& options) {
    LoadReport report;
    report.options = options;
    const auto scratch = std::filesystem::temp_directory_path() /
                         ("neatfx-bench-serve-" + std::to_string(Clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(scratch);
    const std::string db = options.db.empty() ? "sqlite:" + (scratch / "gallery.sqlite").string() : options.db;
    auto store = gallery::open_repository(db, options.seed);
    std::vector<std::string> tokens;
    for (int p = 0; p < options.publishers; ++p) tokens.push_back(store->add_user("bench-" + std::to_string(p)));

    ServerOptions so;
    so.data = scratch / "data";
    so.threads = options.threads > 0 ? options.threads : options.readers + options.publishers + 8;
    so.writes_per_second = 1e9;  // the limiter is not what this measures
    so.write_burst = 1e9;
    report.server_threads = so.threads;
    GalleryServer srv(*store, so);
    const int port = srv.bind("127.0.0.1", 0);
    if (port < 0) throw std::runtime_error("bench serve: cannot bind a loopback port");
    std::thread serving([&] { srv.run(); });
    const std::string url = "http://127.0.0.1:" + std::to_string(port);

    // The effects: a few random ones per class, each publish made distinct by its notes.
    std::vector<evo::EffectAsset> bases;
    for (const fx::EffectClass cls : fx::kEffectClasses) {
        for (auto& a : evo::editor_reset(cls, fx::default_settings(cls), {}, 2, options.seed)) bases.push_back(std::move(a));
    }
    std::atomic<int64_t> serial{0};
    const auto next_file = [&] {
        const int64_t k = serial++;
        evo::EffectAsset a = bases[static_cast<size_t>(k) % bases.size()];
        a.metadata.notes = "bench serve effect " + std::to_string(k);
        return io::effect_to_text(a);
    };

    Shared shared;
    // Seed effects so the readers have files to fetch from the start.
    for (int i = 0; i < std::max(1, options.publishers); ++i) {
        const std::string bytes = next_file();
        const PublishAnswer a = publish(url, tokens.empty() ? store->add_user("bench-seed") : tokens[0], "seed", {}, bytes);
        if (!a.ok()) throw std::runtime_error("bench serve: the seed publish failed: " + a.error);
        shared.published.push_back(std::make_shared<PublishedEffect::element_type>(a.id, bytes));
    }

    const auto started = Clock::now();
    const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.seconds));
    std::vector<std::thread> threads;
    for (int p = 0; p < options.publishers; ++p) {
        threads.emplace_back([&, p] {
            httplib::Client c(url);
            c.set_keep_alive(true);
            use_client_settings(c);
            const httplib::Headers auth{{"Authorization", "Bearer " + tokens[static_cast<size_t>(p)]}};
            std::vector<double> ms;
            while (Clock::now() < deadline) {
                const std::string bytes = next_file();
                const auto t = Clock::now();
                const auto res = c.Post("/api/effects?title=bench", auth, bytes, "application/json");
                ms.push_back(ms_since(t));
                const auto j = res && res->status == 201 ? nlohmann::json::parse(res->body, nullptr, false) : nlohmann::json();
                if (!j.is_object() || !j.contains("id") || !j["id"].is_string()) {
                    shared.error(describe(res, "publish", ms.back()));
                    continue;
                }
                std::lock_guard lock(shared.mutex);
                shared.published.push_back(std::make_shared<PublishedEffect::element_type>(j["id"].get<std::string>(), bytes));
                if (ms.back() > options.slow_publish_ms) ++shared.slow_publishes;
            }
            std::lock_guard lock(shared.mutex);
            shared.publish_ms.insert(shared.publish_ms.end(), ms.begin(), ms.end());
        });
    }
    ReaderResults read = run_readers(port, options.readers, options.reader_loops, deadline, options.seed, [&shared](Rng& rng) {
        std::lock_guard lock(shared.mutex);
        return shared.published[rng.below(shared.published.size())];
    });
    for (auto& t : threads) t.join();
    report.seconds = ms_since(started) / 1000.0;

    // Every acknowledged publish, read back through the server and compared.
    httplib::Client c(url);
    c.set_keep_alive(true);
    use_client_settings(c);
    for (const auto& p : shared.published) {
        const auto& [id, bytes] = *p;
        const auto res = c.Get("/api/effects/" + id);
        if (res && res->status == 200 && res->body == bytes) ++report.identical;
    }
    srv.stop();
    serving.join();
    report.published = static_cast<int64_t>(shared.published.size());
    report.slow_publishes = shared.slow_publishes;
    report.stored = store->effect_count();
    report.list = summarise(std::move(read.list_ms));
    report.file = summarise(std::move(read.file_ms));
    report.publish = summarise(shared.publish_ms);
    report.errors = shared.errors + read.errors;
    report.error_samples = read.samples;
    report.error_samples.insert(report.error_samples.end(), shared.samples.begin(), shared.samples.end());
    report.mismatched_reads = read.mismatched;
    std::error_code ec;
    std::filesystem::remove_all(scratch, ec);
    return report;
}

}  // namespace neatfx::server
