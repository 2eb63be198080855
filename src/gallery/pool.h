// A bounded pool of database connections shared by the server's threads: a thread takes one
// (made on demand, up to the bound; else it waits for one to come back) and returns it when the
// lease ends. A connection that failed mid-call is dropped rather than returned.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace neatfx::gallery {

template <class Connection>
class Pool {
public:
    Pool(size_t bound, std::function<std::unique_ptr<Connection>()> make) : bound_(bound), make_(std::move(make)) {}

    class Lease {
    public:
        Lease(Pool& pool, std::unique_ptr<Connection> c) : pool_(&pool), c_(std::move(c)) {}
        Lease(Lease&& other) noexcept : pool_(other.pool_), c_(std::move(other.c_)), broken_(other.broken_) {
            other.pool_ = nullptr;
        }
        Lease& operator=(Lease&&) = delete;
        ~Lease() {
            if (pool_ != nullptr) pool_->put_back(std::move(c_), broken_);
        }
        Connection& operator*() { return *c_; }
        Connection* operator->() { return c_.get(); }
        /// Drops the connection at the end of the lease instead of returning it.
        void mark_broken() { broken_ = true; }

    private:
        Pool* pool_;
        std::unique_ptr<Connection> c_;
        bool broken_ = false;
    };

    /// A connection for this thread; throws what the factory throws.
    Lease take() {
        std::unique_lock lock(mutex_);
        free_cv_.wait(lock, [this] { return !idle_.empty() || made_ < bound_; });
        if (!idle_.empty()) {
            auto c = std::move(idle_.back());
            idle_.pop_back();
            return Lease(*this, std::move(c));
        }
        ++made_;
        lock.unlock();
        try {
            return Lease(*this, make_());
        } catch (...) {
            lock.lock();
            --made_;
            free_cv_.notify_one();
            throw;
        }
    }

private:
    void put_back(std::unique_ptr<Connection> c, bool broken) {
        std::lock_guard lock(mutex_);
        if (broken || c == nullptr) {
            --made_;
        } else {
            idle_.push_back(std::move(c));
        }
        free_cv_.notify_one();
    }

    size_t bound_;
    std::function<std::unique_ptr<Connection>()> make_;
    std::mutex mutex_;
    std::condition_variable free_cv_;
    std::vector<std::unique_ptr<Connection>> idle_;
    size_t made_ = 0;
};

}  // namespace neatfx::gallery
