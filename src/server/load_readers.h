// The load's readers (load.h): the readers' keep-alive connections driven by a few event loops
// (epoll), so that 200 closed-loop readers cost the machine little more than their requests'
// system calls, not 200 client threads competing with the server for the cores.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "neat/random.h"

namespace neatfx::server {

/// A published effect: its id and the bytes published.
using PublishedEffect = std::shared_ptr<const std::pair<std::string, std::string>>;

struct ReaderResults {
    std::vector<double> list_ms, file_ms;
    int64_t errors = 0;                 ///< failed requests (connection, status, bad answer)
    std::vector<std::string> samples;   ///< the first few, with the time each took
    int64_t mismatched = 0;             ///< file reads whose bytes differed from what was published
};

/// Runs `readers` connections to 127.0.0.1:`port`, shared out over `loops` threads (clamped to
/// 1..readers), until `deadline`, each connection with no pause between requests:
/// even requests list the newest 20, odd ones read a whole file chosen by `pick` (with the
/// connection's own generator, seeded from `seed`). Each waits at most 5 s for an answer.
/// Throws std::runtime_error if no epoll set can be made.
ReaderResults run_readers(int port, int readers, int loops, std::chrono::steady_clock::time_point deadline,
                          uint64_t seed, const std::function<PublishedEffect(Rng&)>& pick);

}  // namespace neatfx::server
