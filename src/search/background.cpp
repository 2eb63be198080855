// The background search (search/background.h): a std::jthread that owns the search's thread
// pool, its progress in atomics; toward an effect's behaviour or a TargetDistance.
#include "search/background.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <utility>

#include "net/thread_pool.h"

namespace neatfx::search {

BackgroundSearch::BackgroundSearch(evo::EffectAsset target, SearchOptions options, size_t threads)
    : BackgroundSearch(std::move(target), std::nullopt, std::move(options), threads) {}

BackgroundSearch::BackgroundSearch(evo::EffectAsset like, TargetDistance fitness, SearchOptions options,
                                   size_t threads)
    : BackgroundSearch(std::move(like), std::optional<TargetDistance>(std::move(fitness)), std::move(options),
                       threads) {}

BackgroundSearch::BackgroundSearch(evo::EffectAsset target, std::optional<TargetDistance> fitness,
                                   SearchOptions options, size_t threads)
    : target_(std::move(target)),
      fitness_(std::move(fitness)),
      options_(std::move(options)),
      threads_(threads > 0 ? threads : std::max<size_t>(2, std::thread::hardware_concurrency()) - 1),
      started_(std::chrono::steady_clock::now()),
      best_(std::numeric_limits<double>::infinity()) {
    thread_ = std::jthread([this] {
        try {
            net::ThreadPool pool(threads_);
            const SearchProgress progress = [this](size_t evaluations, double best) {
                evaluations_.store(evaluations, std::memory_order_relaxed);
                best_.store(best, std::memory_order_relaxed);
            };
            result_ = fitness_ ? search_toward(target_, *fitness_, options_, &pool, progress, &cancel_)
                               : search_toward(target_, options_, &pool, progress, &cancel_);
        } catch (const std::exception& e) {
            error_ = e.what();
        }
        finished_.store(true, std::memory_order_release);
        finished_.notify_all();
    });
}

BackgroundSearch::~BackgroundSearch() {
    cancel();
    if (thread_.joinable()) thread_.join();
}

double BackgroundSearch::fraction() const {
    double f = 0.0;
    if (options_.evaluations > 0) f = static_cast<double>(evaluations()) / static_cast<double>(options_.evaluations);
    if (options_.seconds > 0.0)
        f = std::max(f, std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() / options_.seconds);
    return std::clamp(f, 0.0, 1.0);
}

}  // namespace neatfx::search
