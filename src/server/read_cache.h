// Caches of the server's read answers (server.cpp): the files of published effects, which never
// change, bounded by their bytes with the least recently used dropped first; and the list
// answers, each valid in one write generation: every publish and rating of this server remakes
// the most asked-for ones and starts a new generation before it is acknowledged.
#pragma once

#include <pthread.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace neatfx::server {

using SharedText = std::shared_ptr<const std::string>;

/// A readers-writer lock on which a waiting writer holds back new readers (glibc's
/// PTHREAD_RWLOCK_PREFER_WRITER_NONRECURSIVE_NP). std::shared_mutex prefers readers, and the
/// readers of a busy server may never all leave at once.
class WriterFirstLock {
public:
    WriterFirstLock();
    ~WriterFirstLock();
    WriterFirstLock(const WriterFirstLock&) = delete;
    WriterFirstLock& operator=(const WriterFirstLock&) = delete;
    void lock();
    void unlock();
    void lock_shared();
    void unlock_shared();

private:
    pthread_rwlock_t lock_;
};

/// Published files by id, at most `capacity` bytes of them in all (0: none kept). From
/// kShardedFrom bytes the files are shared out by id over kShards shards, each with a share of
/// the capacity and a lock of its own, so a put holds back only its shard's readers. Lookups share
/// a shard's lock (a reader descheduled while holding it delays no other reader); a hit only
/// marks its entry as used. Room is made by the CLOCK rule, LRU's usual stand-in: a hand sweeps a
/// shard's entries in turn, unmarking the used and dropping the first unused, so a put costs a
/// few steps however many files are kept (an exact least-recently-used search scanned every
/// entry under the exclusive lock, which held back every read once the files outgrew the cache).
class FileCache {
public:
    static constexpr size_t kShards = 16;
    static constexpr size_t kShardedFrom = size_t{16} << 20;

    explicit FileCache(size_t capacity);
    ~FileCache();
    FileCache(const FileCache&) = delete;
    FileCache& operator=(const FileCache&) = delete;
    /// The file, or null when not kept; a hit marks it used.
    SharedText get(const std::string& id);
    /// Keeps the file, dropping files of its shard not used since the hand last passed them until
    /// the shard's fit its share (never the file being put); a file larger than a shard's share is
    /// not kept.
    void put(const std::string& id, SharedText bytes);
    size_t bytes() const;

private:
    class Shard;
    Shard& shard(const std::string& id) const;
    std::vector<std::unique_ptr<Shard>> shards_;
};

/// Answers kept at most; answers of older generations make room first.
inline constexpr size_t kMaxCachedLists = 64;
/// Answers remade after a write: the most recently asked for; the others are dropped by it.
inline constexpr size_t kRemadeLists = 8;
/// How long an answer is kept at most, so that writes by another process on the same database
/// (which this server's writes do not announce) show within it.
inline constexpr std::chrono::milliseconds kMaxListAge{1000};

/// List answers by their query, each valid only in the write generation it was made in.
/// After each write of this server, and before its answer, written() remakes the most asked-for
/// answers from a read of the store begun after the write and makes them current in a new
/// generation at once; until then readers are served the answers from before, as the write is
/// not acknowledged yet. So an acknowledged write is in every later list, and readers do not
/// wait for the store after a write. A missing answer is made by one request; the others asking
/// for it in the same generation wait for that one instead of reading the store beside it.
class ListCache {
public:
    using Make = std::function<std::string()>;
    /// The current answer to `query`, else `make()`'s (then kept, with `make` to remake it).
    /// Rethrows what make() throws.
    SharedText answer(const std::string& query, const Make& make);
    /// Call after every write that may have changed the store (committed, or failed with its
    /// outcome unknown), before answering it. Remakes concurrent writers' answers once where
    /// one read of the store covers them all; an answer whose remake throws is dropped.
    void written();

private:
    using Clock = std::chrono::steady_clock;
    struct Entry {
        uint64_t generation;
        Clock::time_point made;
        SharedText text;
        Make make;
        std::shared_ptr<std::atomic<int64_t>> used;  ///< the steady clock's count at the last hit
    };
    void keep(const std::string& query, Entry entry);

    std::atomic<uint64_t> generation_{0};
    WriterFirstLock mutex_;  ///< over the three below; shared by lookups
    std::condition_variable_any made_;
    std::unordered_map<std::string, Entry> answers_;
    std::set<std::pair<std::string, uint64_t>> making_;  ///< (query, generation) being made now

    std::atomic<uint64_t> writes_{0};  ///< writes counted by written(), each after it finished
    std::mutex remaking_;              ///< written()'s remakes, one at a time
    uint64_t covered_ = 0;             ///< writes_ before the last remake's read of the store
};

}  // namespace neatfx::server
