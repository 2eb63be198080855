// Hostile requests: malformed and oversized uploads, NaN weights, markup in titles, path-like
// ids, bad tokens, too many requests. Each gets the right status and a JSON message, and the
// store holds nothing it should not (its rows counted after).
#include <regex>

#include <nlohmann/json.hpp>

#include "gallery/upload.h"
#include "tests/server/server_fixture.h"

namespace neatfx::server::testing {
namespace {

using nlohmann::json;

/// The answer has the status and a non-empty JSON "error".
void expect_refused(const httplib::Result& r, int status, const std::string& what) {
    ASSERT_TRUE(r) << what;
    EXPECT_EQ(r->status, status) << what << ": " << r->body;
    const json j = json::parse(r->body, nullptr, false);
    ASSERT_TRUE(j.is_object()) << what << ": " << r->body;
    EXPECT_FALSE(j.value("error", "").empty()) << what;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/json") << what;
}

TEST_F(ServerTest, MalformedFilesAreRefusedWithTheLoadersMessage) {
    const std::string good = effect_file(1);
    const std::vector<std::string> bad{"", "not json", "{}", "[1, 2]", good.substr(0, good.size() / 2),
                                       std::string("\x00\xff\xfe binary", 10), std::string(100000, '['),
                                       std::regex_replace(good, std::regex("\"version\": 3"), "\"version\": 99")};
    ASSERT_NE(bad.back(), good);
    for (const auto& body : bad) {
        const auto r = post(body, "?title=x", ada_);
        expect_refused(r, 400, "body of " + std::to_string(body.size()) + " bytes");
        EXPECT_NE(r->body.find("not a valid effect file"), std::string::npos) << r->body;
    }
    EXPECT_EQ(store_->effect_count(), 0);
}

TEST_F(ServerTest, NonFiniteWeightsAreRefused) {
    const std::string good = effect_file(2);
    const std::regex weight("\"weight\": [-0-9.e]+");
    ASSERT_TRUE(std::regex_search(good, weight));
    for (const char* value : {"NaN", "nan", "Infinity", "1e999", "-1e999", "1e7"}) {
        const std::string body = std::regex_replace(good, weight, std::string("\"weight\": ") + value,
                                                    std::regex_constants::format_first_only);
        expect_refused(post(body, "?title=x", ada_), 400, value);
    }
    EXPECT_EQ(store_->effect_count(), 0);
}

TEST_F(ServerTest, OversizedBodiesAndBadTitlesAreRefused) {
    const std::string file = effect_file(3);
    std::string huge = file;
    huge.insert(huge.size() - 2, std::string(gallery::kMaxUploadBytes, ' '));
    expect_refused(post(huge, "?title=x", ada_), 413, "a body over the cap");
    expect_refused(post(file, "", ada_), 400, "no title");
    expect_refused(post(file, "?title=a&title=b", ada_), 400, "two titles");
    expect_refused(post(file, "?title=", ada_), 400, "an empty title");
    expect_refused(post(file, "?title=" + std::string(gallery::kMaxTitleBytes + 1, 't'), ada_), 400, "a long title");
    expect_refused(post(file, "?title=a%0Ab", ada_), 400, "a newline in the title");
    expect_refused(post(file, "?title=%FF%FE", ada_), 400, "a title that is not UTF-8");
    EXPECT_EQ(store_->effect_count(), 0);
    ASSERT_EQ(post(file, "?title=" + std::string(gallery::kMaxTitleBytes, 't'), ada_)->status, 201);
}

TEST_F(ServerTest, ScriptInATitleIsStoredRawAndEscapedInJson) {
    const std::string title = "<script>alert('x')</script> & \"quotes\"";
    const std::string id = publish(effect_file(4), title);
    EXPECT_EQ(store_->record(id)->title, title);
    const auto r = client_->Get("/api/effects");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->body.find("<script>"), std::string::npos) << r->body;
    EXPECT_EQ(r->body.find('<'), std::string::npos);
    EXPECT_NE(r->body.find("\\u003cscript\\u003e"), std::string::npos);
    EXPECT_EQ(r->get_header_value("X-Content-Type-Options"), "nosniff");
    const json rows = json::parse(r->body);
    EXPECT_EQ(rows[0]["title"], title);
}

TEST_F(ServerTest, PathLikeIdsAreNotFound) {
    const std::string id = publish(effect_file(5));
    for (const std::string& path : std::vector<std::string>{"/api/effects/../etc/passwd", "/api/effects/..%2Fetc%2Fpasswd", "/api/effects/%2e%2e",
                                   "/api/effects/%2e%2e/preview.gif", "/api/effects/..", "/api/effects/" + id + "%00",
                                   "/api/effects/" + id.substr(0, 15) + "G", "/api/effects/ABCDEF0123456789",
                                   "/api/effects/%2e%2e%2f%2e%2e%2fgallery.sqlite/lineage", "/api/nothing"}) {
        expect_refused(client_->Get(path), 404, path);
    }
    const std::string file = effect_file(6);
    expect_refused(post(file, "?title=x&parent=..%2F..%2Fetc%2Fpasswd", ada_), 400, "a path as parent");
    expect_refused(post(file, "?title=x&parent=00000000deadbeef", ada_), 404, "an unknown parent");
    expect_refused(post(file, "?title=x&parent=" + id + "&parent=00000000deadbeef", ada_), 404, "one unknown parent");
    EXPECT_EQ(store_->effect_count(), 1);
    EXPECT_TRUE(std::filesystem::is_empty(dir_ / "data" / "previews"));  // no file named from a request
}

TEST_F(ServerTest, BadOrMissingTokensAre401) {
    const std::string file = effect_file(7);
    const auto none = post(file, "?title=x", "");
    expect_refused(none, 401, "no token");
    EXPECT_EQ(none->get_header_value("WWW-Authenticate"), "Bearer");
    std::string wrong = ada_;
    wrong[0] = wrong[0] == 'a' ? 'b' : 'a';
    expect_refused(post(file, "?title=x", wrong), 401, "a wrong token");
    expect_refused(post(file, "?title=x", ada_ + "x"), 401, "a token with a byte more");
    expect_refused(post(file, "?title=x", std::string(4000, 'z')), 401, "a long token");
    const auto basic = client_->Post("/api/effects?title=x", {{"Authorization", "Basic " + ada_}}, file, "application/json");
    expect_refused(basic, 401, "Basic instead of Bearer");
    EXPECT_EQ(store_->effect_count(), 0);
}

TEST_F(ServerTest, RateLimitPerTokenAnswers429) {
    const std::string file = effect_file(8);
    for (int i = 0; i < 20; ++i) ASSERT_EQ(post(file, "?title=x", ada_)->status, 201) << i;  // the burst
    const auto over = post(file, "?title=x", ada_);
    expect_refused(over, 429, "past the burst");
    EXPECT_EQ(over->get_header_value("Retry-After"), "1");
    EXPECT_EQ(store_->effect_count(), 20);
    EXPECT_EQ(post(file, "?title=x", bob_)->status, 201);  // another token has its own bucket
    clock_ = clock_ + 1.0;                                 // one second refills one request
    EXPECT_EQ(post(file, "?title=x", ada_)->status, 201);
    expect_refused(post(file, "?title=x", ada_), 429, "again past the refill");
    EXPECT_EQ(store_->effect_count(), 22);
}

TEST(Upload, RefusalsStoreNothingAndSuccessKeepsTheBytes) {
    auto store = gallery::open_repository("sqlite::memory:", 1);
    store->add_user("ada");
    gallery::Upload u;
    u.author = "ada";
    u.title = "t";
    u.body = "{}";
    EXPECT_FALSE(gallery::upload_effect(*store, u).record);
    const std::string file = effect_file(9);
    u.body = file;
    u.parents = {"not-an-id"};
    const auto bad_parent = gallery::upload_effect(*store, u);
    EXPECT_FALSE(bad_parent.record);
    EXPECT_EQ(bad_parent.kind, gallery::ErrorKind::BadInput);
    u.parents.clear();
    const auto ok = gallery::upload_effect(*store, u);
    ASSERT_TRUE(ok.record) << ok.error;
    EXPECT_EQ(store->file(ok.record->id), file);
    EXPECT_EQ(store->effect_count(), 1);
}

}  // namespace
}  // namespace neatfx::server::testing
