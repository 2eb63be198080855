// The store's tests, run against both implementations (value-parameterised: "sqlite" and
// "postgresql"); the PostgreSQL ones start their own cluster (pg_cluster.h) and fail, not skip,
// when it cannot start.
#include <atomic>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "gallery/repository.h"
#include "gallery/token.h"
#include "tests/gallery/pg_cluster.h"

namespace neatfx::gallery {
namespace {

testing::PgCluster& cluster() {
    static testing::PgCluster c;  // started on first use, stopped at exit
    return c;
}

class StoreTest : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const int n = counter++;
        if (GetParam() == "sqlite") {
            dir_ = std::filesystem::temp_directory_path() / ("neatfx-store-" + std::to_string(getpid()) + "-" + std::to_string(n));
            std::filesystem::remove_all(dir_);
            std::filesystem::create_directories(dir_);
            address_ = "sqlite:" + (dir_ / "gallery.sqlite").string();
        } else {
            ASSERT_TRUE(cluster().error().empty()) << "PostgreSQL did not start: " << cluster().error();
            const std::string db = "t" + std::to_string(n);
            cluster().create_database(db);
            address_ = cluster().uri(db);
        }
        store_ = open_repository(address_, 42);
        token_ = store_->add_user("ada");
    }
    void TearDown() override {
        store_.reset();
        if (!dir_.empty()) std::filesystem::remove_all(dir_);
    }

    Publication pub(const std::string& file, std::vector<std::string> parents = {}) const {
        Publication p;
        p.file = file;
        p.title = "title of " + file;
        p.author = "ada";
        p.effect_class = "generic";
        p.parents = std::move(parents);
        p.created = 1700000000;
        return p;
    }

    std::filesystem::path dir_;
    std::string address_, token_;
    std::unique_ptr<Repository> store_;
};

std::vector<std::string> ids(const std::vector<EffectRecord>& rows) {
    std::vector<std::string> out;
    for (const auto& r : rows) out.push_back(r.id);
    return out;
}

TEST_P(StoreTest, MigratesOnceAndReopensWithItsData) {
    EXPECT_EQ(store_->schema_version(), kSchemaVersion);
    const std::string id = store_->publish(pub("kept")).id;
    store_.reset();
    store_ = open_repository(address_);
    EXPECT_EQ(store_->schema_version(), kSchemaVersion);
    EXPECT_EQ(store_->file(id), "kept");
    EXPECT_TRUE(store_->user_for_token(token_).has_value());
}

TEST_P(StoreTest, TokensAreHashedAndLookedUp) {
    ASSERT_EQ(token_.size(), 64u);
    EXPECT_EQ(store_->user_for_token(token_), "ada");
    std::string wrong = token_;
    wrong.back() = wrong.back() == '0' ? '1' : '0';
    EXPECT_EQ(store_->user_for_token(wrong), std::nullopt);
    EXPECT_EQ(store_->user_for_token(""), std::nullopt);
    EXPECT_EQ(store_->user_for_token(std::string(10000, 'a')), std::nullopt);
    const std::string second = store_->add_user("ada");  // a new token; the old one stays valid
    EXPECT_NE(second, token_);
    EXPECT_EQ(store_->user_for_token(second), "ada");
    EXPECT_EQ(store_->user_for_token(token_), "ada");
    EXPECT_EQ(store_->user_for_token(store_->add_user("bob")), "bob");
    for (const char* bad : {"", "with space", "tab\t", "\xc3\xa9t\xc3\xa9"}) {
        try {
            store_->add_user(bad);
            ADD_FAILURE() << "accepted the user name \"" << bad << "\"";
        } catch (const StoreError& e) {
            EXPECT_EQ(e.kind, ErrorKind::BadInput);
        }
    }
    EXPECT_TRUE(hashes_equal(token_hash(token_), token_hash(token_)));
    EXPECT_FALSE(hashes_equal(token_hash(token_), token_hash(wrong)));
}

TEST_P(StoreTest, PublishKeepsTheExactBytesAndTheRecord) {
    const std::string bytes = std::string("{\"a\": 1}\r\n\0\xff tail", 17);
    Publication p = pub(bytes);
    p.title = "<script>alert(1)</script> \xe2\x9c\xa8";
    const EffectRecord r = store_->publish(p);
    EXPECT_TRUE(valid_gallery_id(r.id)) << r.id;
    EXPECT_EQ(store_->file(r.id), bytes);
    const auto back = store_->record(r.id);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, r);
    EXPECT_EQ(back->title, p.title);
    EXPECT_EQ(back->author, "ada");
    EXPECT_EQ(back->created, 1700000000);
    EXPECT_EQ(store_->effect_count(), 1);
}

TEST_P(StoreTest, UnknownAndMalformedIdsReadAsMissing) {
    store_->publish(pub("x"));
    for (const char* id : {"0123456789abcdef", "../etc/passwd", "%2e%2e", "0123456789ABCDEF", "", "0123456789abcdef0"}) {
        EXPECT_EQ(store_->file(id), std::nullopt) << id;
        EXPECT_EQ(store_->record(id), std::nullopt) << id;
        EXPECT_EQ(store_->lineage(id), std::nullopt) << id;
        EXPECT_EQ(store_->children(id), std::nullopt) << id;
    }
}

TEST_P(StoreTest, BadParentsStoreNothing) {
    const std::string a = store_->publish(pub("a")).id;
    const auto expect_refused = [&](std::vector<std::string> parents, ErrorKind kind, const std::string& says = "",
                                    const std::string& author = "ada") {
        Publication p = pub("child", parents);
        p.author = author;
        try {
            store_->publish(p);
            ADD_FAILURE() << "published with bad parents or author";
        } catch (const StoreError& e) {
            EXPECT_EQ(e.kind, kind) << e.what();
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
        EXPECT_EQ(store_->effect_count(), 1);
    };
    expect_refused({a, "00000000deadbeef", "00000000deadbee0"}, ErrorKind::NotFound, "parent 00000000deadbeef: no such effect");
    expect_refused({a}, ErrorKind::NotFound, "no such user: nobody", "nobody");
    expect_refused({"../etc/passwd"}, ErrorKind::BadInput);
    expect_refused({a, a}, ErrorKind::BadInput);
    expect_refused(std::vector<std::string>(65, a), ErrorKind::BadInput);
    Publication untitled = pub("u");
    untitled.title = "";
    EXPECT_THROW(store_->publish(untitled), StoreError);
    untitled.title = std::string(kMaxTitleBytes + 1, 't');
    EXPECT_THROW(store_->publish(untitled), StoreError);
    untitled.title = "bad \xff utf-8";
    EXPECT_THROW(store_->publish(untitled), StoreError);
    EXPECT_EQ(store_->effect_count(), 1);
}

TEST_P(StoreTest, ListsNewestFirstAndPages) {
    std::vector<std::string> published;
    for (int i = 0; i < 5; ++i) published.push_back(store_->publish(pub("f" + std::to_string(i))).id);
    EXPECT_EQ(ids(store_->list({Sort::New, 2, 0})), (std::vector<std::string>{published[4], published[3]}));
    EXPECT_EQ(ids(store_->list({Sort::New, 2, 2})), (std::vector<std::string>{published[2], published[1]}));
    EXPECT_EQ(ids(store_->list({Sort::New, 2, 4})), (std::vector<std::string>{published[0]}));
    EXPECT_TRUE(store_->list({Sort::New, 2, 5}).empty());
    EXPECT_THROW(store_->list({Sort::New, 0, 0}), StoreError);
    EXPECT_THROW(store_->list({Sort::New, kMaxListLimit + 1, 0}), StoreError);
    EXPECT_THROW(store_->list({Sort::New, 1, -1}), StoreError);
    EXPECT_THROW(store_->list({Sort::New, 1, kMaxListOffset + 1}), StoreError);
}

TEST_P(StoreTest, RatingsReplaceAndOrderTheTopList) {
    const std::string a = store_->publish(pub("a")).id;
    const std::string b = store_->publish(pub("b")).id;
    const std::string c = store_->publish(pub("c")).id;
    store_->add_user("bob");
    store_->rate(a, "ada", 5);
    EffectRecord r = store_->rate(a, "bob", 2);
    EXPECT_DOUBLE_EQ(r.rating, 3.5);
    EXPECT_EQ(r.ratings, 2);
    r = store_->rate(a, "ada", 1);  // replaces ada's 5
    EXPECT_DOUBLE_EQ(r.rating, 1.5);
    EXPECT_EQ(r.ratings, 2);
    store_->rate(b, "ada", 4);
    // top: b (4.0), a (1.5), then the unrated c
    EXPECT_EQ(ids(store_->list({Sort::Top, 10, 0})), (std::vector<std::string>{b, a, c}));
    for (int stars : {0, 6, -1}) EXPECT_THROW(store_->rate(a, "ada", stars), StoreError);
    try {
        store_->rate("00000000deadbeef", "ada", 3);
        ADD_FAILURE() << "rated an unknown effect";
    } catch (const StoreError& e) {
        EXPECT_EQ(e.kind, ErrorKind::NotFound);
    }
    EXPECT_THROW(store_->rate(a, "nobody", 3), StoreError);
    EXPECT_EQ(store_->record(a)->ratings, 2);
}

TEST_P(StoreTest, LineageOldestFirstAndChildren) {
    const std::string a = store_->publish(pub("a")).id;
    const std::string b = store_->publish(pub("b", {a})).id;
    const std::string c = store_->publish(pub("c", {a})).id;
    const std::string d = store_->publish(pub("d", {c, b})).id;  // a crossover, c named first
    EXPECT_EQ(store_->record(d)->parents, (std::vector<std::string>{c, b}));
    EXPECT_EQ(ids(*store_->lineage(d)), (std::vector<std::string>{a, b, c}));  // a once; publish order
    EXPECT_EQ(ids(*store_->lineage(b)), (std::vector<std::string>{a}));
    EXPECT_TRUE(store_->lineage(a)->empty());
    EXPECT_EQ(ids(*store_->children(a)), (std::vector<std::string>{b, c}));
    EXPECT_EQ(ids(*store_->children(b)), (std::vector<std::string>{d}));
    EXPECT_TRUE(store_->children(d)->empty());
}

TEST_P(StoreTest, LineageWalkIsBounded) {
    std::vector<std::string> chain{store_->publish(pub("root")).id};
    for (size_t i = 0; i < kMaxLineage + 20; ++i) chain.push_back(store_->publish(pub("g", {chain.back()})).id);
    const auto line = *store_->lineage(chain.back());
    ASSERT_EQ(line.size(), kMaxLineage);
    EXPECT_EQ(line.back().id, chain[chain.size() - 2]);              // the direct parent, last
    EXPECT_EQ(line.front().id, chain[chain.size() - 1 - kMaxLineage]);  // the newest kMaxLineage kept
}

TEST_P(StoreTest, IdsFollowTheSeed) {
    const std::string first = store_->publish(pub("x")).id;
    store_.reset();
    store_ = open_repository(address_, 42);  // the same seed makes the same id: the store refuses it
    EXPECT_THROW(store_->publish(pub("y")), StoreError);
    EXPECT_EQ(store_->effect_count(), 1);
    store_ = open_repository(address_, 43);
    EXPECT_NE(store_->publish(pub("y")).id, first);
}

TEST_P(StoreTest, ManyThreadsPublishAndRead) {
    constexpr int kThreads = 8, kEach = 15;
    std::vector<std::thread> threads;
    std::atomic<int> mismatches{0};
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            for (int i = 0; i < kEach; ++i) {
                const std::string bytes = "file " + std::to_string(t) + "/" + std::to_string(i);
                const std::string id = store_->publish(pub(bytes)).id;
                if (store_->file(id) != bytes) ++mismatches;
                store_->list({Sort::New, 10, 0});
            }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(mismatches.load(), 0);
    EXPECT_EQ(store_->effect_count(), kThreads * kEach);
}

INSTANTIATE_TEST_SUITE_P(Databases, StoreTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& info) { return info.param; });

TEST(OpenRepository, RefusesOtherAddresses) {
    for (const char* address : {"mysql://x", "", "sqlite", "/tmp/x.db"}) {
        try {
            open_repository(address);
            ADD_FAILURE() << "opened " << address;
        } catch (const StoreError& e) {
            EXPECT_EQ(e.kind, ErrorKind::BadInput);
            EXPECT_NE(std::string(e.what()).find("sqlite:PATH or postgresql://"), std::string::npos);
        }
    }
    EXPECT_THROW(open_repository("sqlite:/nonexistent-folder/x/gallery.sqlite"), StoreError);
}

}  // namespace
}  // namespace neatfx::gallery
