// Rate limits per publishing token: a token bucket per key that holds at most `burst` requests
// and refills at `per_second`. The clock is a function, so tests drive time by hand.
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>

namespace neatfx::server {

class RateLimiter {
public:
    /// `clock`: seconds, never decreasing (default: std::chrono::steady_clock).
    RateLimiter(double per_second, double burst, std::function<double()> clock = {});

    /// Takes one request from `key`'s bucket: 0 if allowed, else the seconds until one is
    /// (for Retry-After). Thread-safe.
    double take(const std::string& key);

private:
    struct Bucket {
        double level = 0;
        double at = 0;
    };
    double per_second_, burst_;
    std::function<double()> clock_;
    std::mutex mutex_;
    std::unordered_map<std::string, Bucket> buckets_;
};

}  // namespace neatfx::server
