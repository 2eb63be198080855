// The file and list caches (read_cache.h).
#include "server/read_cache.h"

#include <iterator>

namespace neatfx::server {

SharedText FileCache::get(const std::string& id) {
    std::lock_guard lock(mutex_);
    const auto it = index_.find(id);
    if (it == index_.end()) return nullptr;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->second;
}

void FileCache::put(const std::string& id, SharedText bytes) {
    if (!bytes || bytes->size() > capacity_) return;
    std::lock_guard lock(mutex_);
    if (index_.contains(id)) return;  // a file never changes: the kept copy is the same
    order_.emplace_front(id, std::move(bytes));
    index_.emplace(id, order_.begin());
    used_ += order_.front().second->size();
    while (used_ > capacity_) {
        const Entry& last = order_.back();
        used_ -= last.second->size();
        index_.erase(last.first);
        order_.pop_back();
    }
}

size_t FileCache::bytes() const {
    std::lock_guard lock(mutex_);
    return used_;
}

SharedText ListCache::answer(const std::string& query, const std::function<std::string()>& make) {
    std::unique_lock lock(mutex_);
    for (;;) {
        // Loaded after every write acknowledged before this request advanced it.
        const uint64_t generation = generation_.load();
        const auto it = answers_.find(query);
        if (it != answers_.end() && it->second.generation == generation && Clock::now() - it->second.made <= kMaxListAge) {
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
        keep(query, Entry{generation, Clock::now(), text});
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

}  // namespace neatfx::server
