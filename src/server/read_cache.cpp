// The file and list caches (read_cache.h).
#include "server/read_cache.h"

#include <algorithm>
#include <shared_mutex>
#include <vector>

namespace neatfx::server {

WriterFirstLock::WriterFirstLock() {
    pthread_rwlockattr_t attr;
    pthread_rwlockattr_init(&attr);
    pthread_rwlockattr_setkind_np(&attr, PTHREAD_RWLOCK_PREFER_WRITER_NONRECURSIVE_NP);
    pthread_rwlock_init(&lock_, &attr);
    pthread_rwlockattr_destroy(&attr);
}

WriterFirstLock::~WriterFirstLock() { pthread_rwlock_destroy(&lock_); }
void WriterFirstLock::lock() { pthread_rwlock_wrlock(&lock_); }
void WriterFirstLock::unlock() { pthread_rwlock_unlock(&lock_); }
void WriterFirstLock::lock_shared() { pthread_rwlock_rdlock(&lock_); }
void WriterFirstLock::unlock_shared() { pthread_rwlock_unlock(&lock_); }

namespace {

int64_t ticks() { return std::chrono::steady_clock::now().time_since_epoch().count(); }

}  // namespace

/// One shard of the file cache: its files, their clock and its lock.
class FileCache::Shard {
public:
    explicit Shard(size_t capacity) : capacity_(capacity) {}

    SharedText get(const std::string& id) {
        std::shared_lock lock(mutex_);
        const auto it = entries_.find(id);
        if (it == entries_.end()) return nullptr;
        it->second.used.store(true, std::memory_order_relaxed);
        return it->second.bytes;
    }

    void put(const std::string& id, SharedText bytes) {
        if (!bytes || bytes->size() > capacity_) return;
        std::unique_lock lock(mutex_);
        const size_t size = bytes->size();
        const size_t slot = free_.empty() ? ring_.size() : free_.back();
        const auto [it, added] = entries_.try_emplace(id, std::move(bytes), slot);
        if (!added) return;  // a file never changes
        if (slot == ring_.size()) {
            ring_.push_back(&*it);
        } else {
            free_.pop_back();
            ring_[slot] = &*it;
        }
        used_ += size;
        while (used_ > capacity_) drop_one(&*it);
    }

    size_t bytes() const {
        std::shared_lock lock(mutex_);
        return used_;
    }

private:
    struct Entry {
        Entry(SharedText b, size_t s) : bytes(std::move(b)), slot(s) {}
        SharedText bytes;
        size_t slot;                    ///< its place on the clock (ring_)
        std::atomic<bool> used{false};  ///< read since the hand last passed it
    };
    using Node = std::pair<const std::string, Entry>;

    /// Drops the first file after the hand not used since it last passed (not `keep`). There is
    /// one: the kept are over the capacity, and `keep` alone is within it.
    void drop_one(const Node* keep) {
        for (;; hand_ = (hand_ + 1) % ring_.size()) {
            Node* node = ring_[hand_];
            if (!node || node == keep) continue;
            if (node->second.used.exchange(false, std::memory_order_relaxed)) continue;  // a second chance
            used_ -= node->second.bytes->size();
            ring_[hand_] = nullptr;
            free_.push_back(hand_);
            entries_.erase(entries_.find(node->first));
            return;
        }
    }

    mutable WriterFirstLock mutex_;
    const size_t capacity_;
    size_t used_ = 0;
    std::unordered_map<std::string, Entry> entries_;
    std::vector<Node*> ring_;   ///< the entries by slot (their nodes stay put as the map grows); null: free
    std::vector<size_t> free_;  ///< free slots of ring_
    size_t hand_ = 0;
};

FileCache::FileCache(size_t capacity) {
    const size_t n = capacity >= kShardedFrom ? kShards : 1;
    for (size_t k = 0; k < n; ++k) shards_.push_back(std::make_unique<Shard>(capacity / n));
}

FileCache::~FileCache() = default;

FileCache::Shard& FileCache::shard(const std::string& id) const { return *shards_[std::hash<std::string>{}(id) % shards_.size()]; }

SharedText FileCache::get(const std::string& id) { return shard(id).get(id); }

void FileCache::put(const std::string& id, SharedText bytes) { shard(id).put(id, std::move(bytes)); }

size_t FileCache::bytes() const {
    size_t sum = 0;
    for (const auto& s : shards_) sum += s->bytes();
    return sum;
}

SharedText ListCache::answer(const std::string& query, const Make& make) {
    {
        std::shared_lock lock(mutex_);
        const auto it = answers_.find(query);
        if (it != answers_.end() && it->second.generation == generation_.load() && Clock::now() - it->second.made <= kMaxListAge) {
            it->second.used->store(ticks(), std::memory_order_relaxed);
            return it->second.text;
        }
    }
    std::unique_lock lock(mutex_);
    for (;;) {
        // At least the generation of every write acknowledged before this request.
        const uint64_t generation = generation_.load();
        const auto now = Clock::now();
        const auto it = answers_.find(query);
        if (it != answers_.end() && it->second.generation == generation && now - it->second.made <= kMaxListAge) {
            it->second.used->store(ticks(), std::memory_order_relaxed);
            return it->second.text;
        }
        const std::pair<std::string, uint64_t> job{query, generation};
        if (making_.contains(job)) {  // made from a read of the store begun in this generation
            made_.wait(lock);
            continue;
        }
        making_.insert(job);
        lock.unlock();
        SharedText text;
        try {
            text = std::make_shared<const std::string>(make());
        } catch (...) {
            lock.lock();
            making_.erase(job);
            made_.notify_all();
            throw;
        }
        lock.lock();
        making_.erase(job);
        keep(query, Entry{generation, Clock::now(), text, make, std::make_shared<std::atomic<int64_t>>(ticks())});
        made_.notify_all();
        return text;
    }
}

void ListCache::keep(const std::string& query, Entry entry) {
    if (entry.generation != generation_.load()) return;  // a write came in between: already stale
    if (answers_.size() >= kMaxCachedLists && !answers_.contains(query)) {
        std::erase_if(answers_, [&](const auto& kv) {
            return kv.second.generation != entry.generation || entry.made - kv.second.made > kMaxListAge;
        });
        if (answers_.size() >= kMaxCachedLists) return;
    }
    answers_.insert_or_assign(query, std::move(entry));
}

void ListCache::written() {
    const uint64_t write = ++writes_;
    std::lock_guard turn(remaking_);
    if (covered_ >= write) return;  // a remake whose read began after this write is current already
    const uint64_t covering = writes_.load();  // each write counted so far has finished
    struct Remade {
        int64_t used;  ///< loaded once: readers stamp the entry meanwhile
        std::string query;
        Entry entry;
    };
    std::vector<Remade> remade;
    {
        std::shared_lock lock(mutex_);
        const uint64_t generation = generation_.load();
        for (const auto& [query, entry] : answers_) {
            if (entry.generation == generation) remade.push_back({entry.used->load(), query, entry});
        }
    }
    const size_t n = std::min(remade.size(), kRemadeLists);
    std::partial_sort(remade.begin(), remade.begin() + static_cast<std::ptrdiff_t>(n), remade.end(),
                      [](const Remade& a, const Remade& b) { return a.used > b.used; });
    remade.resize(n);
    std::erase_if(remade, [](Remade& r) {
        try {
            r.entry.text = std::make_shared<const std::string>(r.entry.make());
            r.entry.made = Clock::now();
            return false;
        } catch (...) {
            return true;  // readers will make it (and meet the failure) themselves
        }
    });
    std::lock_guard lock(mutex_);
    const uint64_t generation = ++generation_;
    answers_.clear();
    for (Remade& r : remade) {
        r.entry.generation = generation;
        answers_.emplace(std::move(r.query), std::move(r.entry));
    }
    covered_ = covering;
    made_.notify_all();
}

}  // namespace neatfx::server
