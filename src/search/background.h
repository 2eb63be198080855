// A search toward a target running on a thread of its own with a thread pool of its own, so a
// window keeps drawing: start it, read its progress from any thread, cancel it. The destructor
// cancels and joins (the search stops within about one descriptor per thread).
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <thread>

#include "evo/asset.h"
#include "search/target_search.h"

namespace neatfx::search {

class BackgroundSearch {
public:
    /// Starts search_toward(target, options) on a new thread over a pool of `threads` threads,
    /// that thread included (0: one fewer than the cores, at least one, so the caller's thread
    /// keeps a core).
    BackgroundSearch(evo::EffectAsset target, SearchOptions options, size_t threads = 0);
    /// The same toward `fitness` (a reference clip's look): candidates like `like`
    /// (search_toward's second form).
    BackgroundSearch(evo::EffectAsset like, TargetDistance fitness, SearchOptions options, size_t threads = 0);
    /// Cancels and joins.
    ~BackgroundSearch();
    BackgroundSearch(const BackgroundSearch&) = delete;
    BackgroundSearch& operator=(const BackgroundSearch&) = delete;

    /// Asks the search to stop before its next evaluation; it then ends with result().cancelled.
    void cancel() { cancel_.store(true, std::memory_order_relaxed); }
    bool cancelling() const { return cancel_.load(std::memory_order_relaxed); }
    /// Evaluations so far and the closest distance (infinity before the first batch), any thread.
    size_t evaluations() const { return evaluations_.load(std::memory_order_relaxed); }
    double best() const { return best_.load(std::memory_order_relaxed); }
    /// The share of the budget used, 0..1: the larger of evaluations and wall-clock time.
    double fraction() const;
    /// True once the search has ended (done, cancelled or failed); result() and error() are then final.
    bool finished() const { return finished_.load(std::memory_order_acquire); }
    /// Blocks until finished().
    void wait() const { finished_.wait(false, std::memory_order_acquire); }
    /// The outcome; only meaningful once finished() and when error() is empty.
    const SearchResult& result() const { return result_; }
    /// Why the search failed ("" when it did not): what search_toward threw.
    const std::string& error() const { return error_; }
    const SearchOptions& options() const { return options_; }

private:
    BackgroundSearch(evo::EffectAsset target, std::optional<TargetDistance> fitness, SearchOptions options,
                     size_t threads);

    evo::EffectAsset target_;
    std::optional<TargetDistance> fitness_;  ///< set: toward it, with target_ as the template
    SearchOptions options_;
    size_t threads_;  ///< of the search's own pool, the worker included
    std::chrono::steady_clock::time_point started_;
    std::atomic<bool> cancel_{false};
    std::atomic<size_t> evaluations_{0};
    std::atomic<double> best_;
    SearchResult result_;  ///< written by the worker before finished_ is set
    std::string error_;    ///< likewise
    std::atomic<bool> finished_{false};
    std::jthread thread_;  ///< last: starts once everything it uses exists
};

}  // namespace neatfx::search
