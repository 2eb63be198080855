// The gallery server under load (`neatfx bench serve`): a server on a store, readers that list
// and fetch files, publishers that publish, all over loopback for a fixed time; then every
// published effect is read back and compared byte for byte.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace neatfx::server {

struct LoadOptions {
    std::string db;       ///< the store's address; "" = SQLite in a fresh temporary folder
    int readers = 200;    ///< keep-alive connections, each with no pause between requests
    int reader_loops = 2; ///< threads the readers' connections are shared out over (load_readers.h)
    /// Threads, each with its own token on a keep-alive connection that waits for an answer as
    /// long as neatfx publish and the editor do (kClientTimeoutSeconds).
    int publishers = 20;
    double seconds = 60;
    int threads = 0;      ///< the server's HTTP threads; 0 = one per client and 8 more
    uint64_t seed = 1;    ///< the effects published and the readers' choices
    /// A publish answered later than this is counted apart (5 s: httplib's default wait).
    double slow_publish_ms = 5000.0;
};

struct Latency {
    int64_t count = 0;
    double p50_ms = 0, p99_ms = 0, max_ms = 0;
};

struct LoadReport {
    LoadOptions options;
    int server_threads = 0;
    double seconds = 0;                 ///< measured
    Latency list, file, publish;
    int64_t errors = 0;                 ///< failed requests (connection, status, bad answer)
    std::vector<std::string> error_samples;  ///< the first few
    int64_t published = 0;              ///< acknowledged (201), seed effects included
    int64_t slow_publishes = 0;         ///< acknowledged during the run after more than slow_publish_ms
    int64_t stored = 0;                 ///< the store's count at the end
    int64_t identical = 0;              ///< published effects read back byte-identical at the end
    int64_t mismatched_reads = 0;       ///< file reads during the run that differed from what was published
};

/// Runs the load. Throws gallery::StoreError when the store cannot be opened, std::runtime_error
/// when the server cannot start.
LoadReport run_load(const LoadOptions& options);

}  // namespace neatfx::server
