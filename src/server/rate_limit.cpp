// The token buckets (rate_limit.h).
#include "server/rate_limit.h"

#include <algorithm>
#include <chrono>

namespace neatfx::server {

RateLimiter::RateLimiter(double per_second, double burst, std::function<double()> clock)
    : per_second_(per_second), burst_(std::max(burst, 1.0)), clock_(std::move(clock)) {
    if (!clock_) {
        clock_ = [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
    }
}

double RateLimiter::take(const std::string& key) {
    const double now = clock_();
    std::lock_guard lock(mutex_);
    auto [it, fresh] = buckets_.try_emplace(key, Bucket{burst_, now});
    Bucket& b = it->second;
    if (!fresh) {
        b.level = std::min(burst_, b.level + std::max(0.0, now - b.at) * per_second_);
        b.at = now;
    }
    if (b.level >= 1.0) {
        b.level -= 1.0;
        return 0.0;
    }
    return per_second_ > 0 ? (1.0 - b.level) / per_second_ : 3600.0;
}

}  // namespace neatfx::server
