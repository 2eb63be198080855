// Caches of the server's read answers (server.cpp): the files of published effects, which never
// change, bounded by their bytes with the least recently used dropped first; and the list
// answers, each valid only in the write generation it was made in, which every publish and
// rating of this server advances before it is acknowledged.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>

namespace neatfx::server {

using SharedText = std::shared_ptr<const std::string>;

/// Published files by id, at most `capacity` bytes of them in all (0: none kept).
class FileCache {
public:
    explicit FileCache(size_t capacity) : capacity_(capacity) {}
    /// The file, or null when not kept; a hit becomes the most recently used.
    SharedText get(const std::string& id);
    /// Keeps the file, dropping the least recently used ones past the capacity; a file larger
    /// than the whole capacity is not kept.
    void put(const std::string& id, SharedText bytes);
    size_t bytes() const;

private:
    using Entry = std::pair<std::string, SharedText>;
    mutable std::mutex mutex_;
    const size_t capacity_;
    size_t used_ = 0;
    std::list<Entry> order_;  ///< most recently used first
    std::unordered_map<std::string, std::list<Entry>::iterator> index_;
};

/// Answers kept at most; answers of older generations make room first.
inline constexpr size_t kMaxCachedLists = 64;
/// How long an answer is kept at most, so that writes by another process on the same database
/// (which this server's generation does not see) show within it.
inline constexpr std::chrono::milliseconds kMaxListAge{1000};

/// List answers by their query. An answer serves only in the write generation it was made in,
/// and advance() is called after every write and before it is answered, so an acknowledged
/// write is in every later list. One request makes a missing answer; the others asking for it
/// in the same generation wait for that one instead of reading the store beside it.
class ListCache {
public:
    void advance() { ++generation_; }
    /// The kept answer to `query`, else `make()`'s (then kept). Rethrows what make() throws.
    SharedText answer(const std::string& query, const std::function<std::string()>& make);

private:
    using Clock = std::chrono::steady_clock;
    struct Entry {
        uint64_t generation;
        Clock::time_point made;
        SharedText text;
    };
    void keep(const std::string& query, Entry entry);

    std::atomic<uint64_t> generation_{0};
    std::mutex mutex_;
    std::condition_variable made_;
    std::unordered_map<std::string, Entry> answers_;
    std::set<std::pair<std::string, uint64_t>> making_;  ///< (query, generation) being made now
};

}  // namespace neatfx::server
