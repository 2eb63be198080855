// A bounded pool of database connections shared by the server's threads: a thread takes one
// (made on demand, up to the bound; else it waits, first come first served, for one to come
// back) and returns it when the lease ends. A connection that failed mid-call is dropped.
#pragma once

#include <condition_variable>
#include <deque>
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

    /// A connection for this thread; throws what the factory throws. Waiters are served in the
    /// order they came: a returned connection (or the room to make one) goes to the oldest
    /// waiter, so a thread that asks later cannot take it first (see `Waiter`).
    Lease take() {
        std::unique_lock lock(mutex_);
        Waiter me;
        if (waiters_.empty() && !idle_.empty()) {
            me.connection = std::move(idle_.back());
            idle_.pop_back();
        } else if (waiters_.empty() && made_ < bound_) {
            ++made_;
            me.may_make = true;
        } else {
            waiters_.push_back(&me);
            me.served.wait(lock, [&me] { return me.connection != nullptr || me.may_make; });
        }
        if (me.connection) return Lease(*this, std::move(me.connection));
        lock.unlock();
        try {
            return Lease(*this, make_());
        } catch (...) {
            lock.lock();
            --made_;
            hand_on();
            throw;
        }
    }

    /// Threads waiting in take() now.
    size_t waiting() const {
        std::lock_guard lock(mutex_);
        return waiters_.size();
    }

private:
    /// A thread waiting in take(). Under load a woken thread may wait long for a core; with one
    /// shared condition variable, threads that asked later but were running took the connections
    /// that came back before it ran (bench/RESULTS.md, "Where PostgreSQL's publishes wait").
    struct Waiter {
        std::condition_variable served;
        std::unique_ptr<Connection> connection;  ///< handed to it
        bool may_make = false;                   ///< or the room to make one
    };

    /// The oldest waiter, taken off the queue (mutex_ held, a waiter there). It is woken when
    /// the caller's lock is released.
    Waiter& oldest() {
        Waiter* w = waiters_.front();
        waiters_.pop_front();
        w->served.notify_one();
        return *w;
    }

    /// Gives the oldest waiter the room to make a connection, if there is room (mutex_ held).
    void hand_on() {
        if (waiters_.empty() || made_ >= bound_) return;
        ++made_;
        oldest().may_make = true;
    }

    void put_back(std::unique_ptr<Connection> c, bool broken) {
        std::lock_guard lock(mutex_);
        if (broken || c == nullptr) {
            --made_;
            hand_on();
        } else if (!waiters_.empty()) {
            oldest().connection = std::move(c);
        } else {
            idle_.push_back(std::move(c));
        }
    }

    size_t bound_;
    std::function<std::unique_ptr<Connection>()> make_;
    mutable std::mutex mutex_;
    std::deque<Waiter*> waiters_;  ///< oldest first
    std::vector<std::unique_ptr<Connection>> idle_;
    size_t made_ = 0;
};

}  // namespace neatfx::gallery
