// The read caches (server/read_cache.h): the file cache's byte bound and its CLOCK order (read
// files stay, unread ones go), the list cache's remakes after a write, generations and age; and over HTTP, that an
// acknowledged publish or rating is in the very next list while other clients keep it busy.
#include <sqlite3.h>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/read_cache.h"
#include "tests/server/server_fixture.h"

namespace neatfx::server::testing {
namespace {

using nlohmann::json;

SharedText text(size_t n, char c) { return std::make_shared<const std::string>(n, c); }

TEST(FileCache, KeepsAtMostItsBytesAndDropsOneNotReadSinceTheHandPassed) {
    FileCache cache(100);
    cache.put("a", text(40, 'a'));
    cache.put("b", text(40, 'b'));
    ASSERT_TRUE(cache.get("a"));  // now a is the most recently used
    cache.put("c", text(40, 'c'));
    EXPECT_EQ(cache.bytes(), 80u);
    EXPECT_FALSE(cache.get("b"));
    ASSERT_TRUE(cache.get("a"));
    EXPECT_EQ(*cache.get("a"), std::string(40, 'a'));
    EXPECT_EQ(*cache.get("c"), std::string(40, 'c'));
    cache.put("c", text(40, 'c'));  // kept once
    EXPECT_EQ(cache.bytes(), 80u);
    cache.put("d", text(101, 'd'));  // over the whole capacity: not kept, nothing dropped for it
    EXPECT_FALSE(cache.get("d"));
    EXPECT_EQ(cache.bytes(), 80u);
    FileCache none(0);
    none.put("a", text(1, 'a'));
    EXPECT_FALSE(none.get("a"));
}

// Many more files than fit: the ten read between every two puts are never dropped, the bytes
// stay within the bound, and the files that go are the unread ones.
TEST(FileCache, FilesReadBetweenPutsStayWhileThousandsPassThrough) {
    FileCache cache(1000);
    for (int k = 0; k < 10; ++k) cache.put("hot" + std::to_string(k), text(10, 'h'));
    for (int k = 0; k < 5000; ++k) {
        cache.put("cold" + std::to_string(k), text(10, 'c'));
        for (int h = 0; h < 10; ++h) ASSERT_TRUE(cache.get("hot" + std::to_string(h))) << "hot " << h << " after " << k << " puts";
        ASSERT_LE(cache.bytes(), 1000u);
    }
    EXPECT_EQ(cache.bytes(), 1000u);
    EXPECT_FALSE(cache.get("cold0"));
    EXPECT_TRUE(cache.get("cold4999"));  // the file just put is never the one dropped for it
}

// From kShardedFrom bytes the files are shared out over shards: the whole stays within the
// capacity and near it, and the files read between puts still stay.
TEST(FileCache, AShardedCacheKeepsItsBoundAndWhatIsRead) {
    const size_t capacity = FileCache::kShardedFrom, size = 128 << 10;
    FileCache cache(capacity);
    for (int k = 0; k < 4; ++k) cache.put("hot" + std::to_string(k), text(size, 'h'));
    for (int k = 0; k < 400; ++k) {
        cache.put("cold" + std::to_string(k), text(size, 'c'));
        for (int h = 0; h < 4; ++h) ASSERT_TRUE(cache.get("hot" + std::to_string(h))) << "hot " << h << " after " << k << " puts";
    }
    EXPECT_LE(cache.bytes(), capacity);
    EXPECT_GE(cache.bytes(), capacity - FileCache::kShards * size);  // each shard within one file of full
    cache.put("big", text(capacity / FileCache::kShards + 1, 'b'));  // over a shard's share: not kept
    EXPECT_FALSE(cache.get("big"));
}

/// A maker of answers "NAME 1", "NAME 2", ... counting its calls in `calls`.
ListCache::Make counting(const std::string& name, std::atomic<int>& calls) {
    return [name, &calls] { return name + " " + std::to_string(++calls); };
}

TEST(ListCache, AnswersAreRemadeByAWriteAndServeUntilTheNextOrTheirAge) {
    ListCache cache;
    std::atomic<int> a{0}, b{0};
    EXPECT_EQ(*cache.answer("new/20/0", counting("a", a)), "a 1");
    EXPECT_EQ(*cache.answer("new/20/0", counting("a", a)), "a 1");
    EXPECT_EQ(*cache.answer("new/20/1", counting("b", b)), "b 1");
    cache.written();  // both remade by the write itself
    EXPECT_EQ(a.load(), 2);
    EXPECT_EQ(b.load(), 2);
    EXPECT_EQ(*cache.answer("new/20/0", counting("a", a)), "a 2");
    EXPECT_EQ(*cache.answer("new/20/1", counting("b", b)), "b 2");
    EXPECT_EQ(a.load() + b.load(), 4);
    std::this_thread::sleep_for(kMaxListAge + std::chrono::milliseconds(100));
    EXPECT_EQ(*cache.answer("new/20/0", counting("a", a)), "a 3");
    EXPECT_THROW(cache.answer("top/20/0", []() -> std::string { throw std::runtime_error("store down"); }), std::runtime_error);
    EXPECT_EQ(*cache.answer("top/20/0", counting("c", a)), "c 4");  // a failure is not kept
}

TEST(ListCache, AWriteRemakesOnlyTheMostRecentlyAskedFor) {
    ListCache cache;
    std::vector<std::atomic<int>> calls(kRemadeLists + 2);
    const auto query = [](size_t i) { return "new/20/" + std::to_string(i); };
    for (size_t i = 0; i < calls.size(); ++i) cache.answer(query(i), counting("q", calls[i]));
    cache.written();
    for (size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), i < 2 ? 1 : 2) << i;  // 0, 1 asked for first
    for (size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(*cache.answer(query(i), counting("q", calls[i])), "q 2") << i;
}

TEST(ListCache, ReadersGetTheAnswerFromBeforeAWriteWhileItIsRemade) {
    ListCache cache;
    std::promise<void> remaking, release;
    std::shared_future<void> released = release.get_future().share();
    int made = 0;
    EXPECT_EQ(*cache.answer("new/20/0", [&] {
        if (++made == 2) {  // the write's remake holds here
            remaking.set_value();
            released.wait();
        }
        return "rows " + std::to_string(made);
    }), "rows 1");
    std::thread writer([&] { cache.written(); });
    remaking.get_future().wait();
    EXPECT_EQ(*cache.answer("new/20/0", [] { return std::string("a reader's own read"); }), "rows 1");
    release.set_value();
    writer.join();
    EXPECT_EQ(*cache.answer("new/20/0", [] { return std::string("a reader's own read"); }), "rows 2");
}

TEST(ListCache, ConcurrentMissesInOneGenerationMakeTheAnswerOnce) {
    ListCache cache;
    std::atomic<int> made{0};
    const auto make = [&] {
        ++made;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        return std::string("rows");
    };
    std::vector<std::thread> readers;
    std::atomic<int> right{0};
    for (int i = 0; i < 8; ++i) {
        readers.emplace_back([&] { right += *cache.answer("new/20/0", make) == "rows" ? 1 : 0; });
    }
    for (auto& t : readers) t.join();
    EXPECT_EQ(right.load(), 8);
    EXPECT_EQ(made.load(), 1);
}

std::vector<std::string> listed_ids(httplib::Client& c, const std::string& query) {
    const auto r = c.Get("/api/effects?" + query);
    std::vector<std::string> out;
    const json rows = r && r->status == 200 ? json::parse(r->body, nullptr, false) : json();
    if (rows.is_array()) {
        for (const auto& row : rows) out.push_back(row.value("id", ""));
    }
    return out;
}

TEST_F(ServerTest, AnAcknowledgedPublishIsInTheNextListWhileOthersReadIt) {
    std::atomic<bool> stop{false};
    std::atomic<int> lists{0};
    std::thread reader([&] {  // keeps the cached answer being made and served
        httplib::Client c("127.0.0.1", port_);
        while (!stop) {
            listed_ids(c, "sort=new&limit=20");
            ++lists;
        }
    });
    httplib::Client other("127.0.0.1", port_);
    std::vector<std::string> published;
    for (uint64_t i = 0; i < 15; ++i) {
        const std::string id = publish(effect_file(50 + i), std::to_string(i));
        ASSERT_FALSE(id.empty());
        published.insert(published.begin(), id);
        const auto expected = std::vector<std::string>(published.begin(), published.begin() + std::min<size_t>(published.size(), 20));
        EXPECT_EQ(listed_ids(other, "sort=new&limit=20"), expected) << "after publish " << i;
        EXPECT_EQ(listed_ids(*client_, "sort=new&limit=20"), expected) << "after publish " << i;
    }
    stop = true;
    reader.join();
    EXPECT_GT(lists.load(), 0);
}

TEST_F(ServerTest, AnAcknowledgedRatingIsInTheNextTopList) {
    const std::string a = publish(effect_file(1), "a");
    const std::string b = publish(effect_file(2), "b");
    const auto rate = [&](const std::string& id, const std::string& token, int stars) {
        const auto r = client_->Post("/api/effects/" + id + "/rating", {{"Authorization", "Bearer " + token}},
                                     "{\"stars\": " + std::to_string(stars) + "}", "application/json");
        ASSERT_TRUE(r);
        ASSERT_EQ(r->status, 200) << r->body;
    };
    rate(a, ada_, 4);
    EXPECT_EQ(listed_ids(*client_, "sort=top&limit=2"), (std::vector<std::string>{a, b}));
    EXPECT_EQ(listed_ids(*client_, "sort=top&limit=2"), (std::vector<std::string>{a, b}));  // cached
    rate(b, ada_, 5);
    EXPECT_EQ(listed_ids(*client_, "sort=top&limit=2"), (std::vector<std::string>{b, a}));
    rate(b, bob_, 1);  // b's mean 3 < a's 4
    EXPECT_EQ(listed_ids(*client_, "sort=top&limit=2"), (std::vector<std::string>{a, b}));
}

// A publish keeps its bytes in the file cache: its first read does not go to the store. Shown by
// changing the stored row behind the server's back (never done in use) before that read.
TEST_F(ServerTest, AJustPublishedFileIsReadFromMemory) {
    const std::string file = effect_file(6);
    const std::string id = publish(file);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir_ / "gallery.sqlite").string().c_str(), &db), SQLITE_OK);
    sqlite3_busy_timeout(db, 5000);
    const std::string sql = "UPDATE effects SET file = x'7b7d' WHERE id = '" + id + "'";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    ASSERT_EQ(sqlite3_changes(db), 1);
    sqlite3_close(db);
    ASSERT_EQ(*store_->file(id), "{}");  // the store now holds other bytes
    const auto r = client_->Get("/api/effects/" + id);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->body, file);
}

TEST_F(ServerTest, AFileReadTwiceIsTheSameBytesAndUnknownIdsStay404) {
    const std::string file = effect_file(9);
    const std::string id = publish(file);
    for (int i = 0; i < 2; ++i) {
        const auto r = client_->Get("/api/effects/" + id);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 200);
        EXPECT_EQ(r->body, file);
    }
    EXPECT_EQ(client_->Get("/api/effects/00000000deadbeef")->status, 404);
    EXPECT_EQ(client_->Get("/api/effects/00000000deadbeef")->status, 404);
}

}  // namespace
}  // namespace neatfx::server::testing
