// The HTTP API over loopback (httplib's client): publish and byte-identical read back, the
// list's sorts and pages, lineage and children, ratings, the cached preview GIF.
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/server/server_fixture.h"

namespace neatfx::server::testing {
namespace {

using nlohmann::json;

json body_json(const httplib::Result& r) { return r ? json::parse(r->body, nullptr, false) : json(); }

std::vector<std::string> ids(const json& rows) {
    std::vector<std::string> out;
    if (rows.is_array()) {
        for (const auto& r : rows) out.push_back(r.value("id", ""));
    }
    return out;
}

httplib::Result rate(httplib::Client& c, const std::string& id, const std::string& token, const std::string& body) {
    return c.Post("/api/effects/" + id + "/rating", {{"Authorization", "Bearer " + token}}, body, "application/json");
}

TEST_F(ServerTest, PublishesAndReadsBackTheExactBytes) {
    const std::string file = effect_file(1) + "\n\n";  // trailing bytes the loader allows are kept too
    const auto r = post(file, "?title=Campfire", ada_);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
    const json j = body_json(r);
    const std::string id = j.value("id", "");
    EXPECT_TRUE(gallery::valid_gallery_id(id));
    EXPECT_EQ(j.value("url", ""), "/effects/" + id);
    EXPECT_EQ(r->get_header_value("Location"), "/effects/" + id);
    const auto back = client_->Get("/api/effects/" + id);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->status, 200);
    EXPECT_EQ(back->body, file);
    const json rows = body_json(client_->Get("/api/effects"));
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0]["title"], "Campfire");
    EXPECT_EQ(rows[0]["author"], "ada");
    EXPECT_EQ(rows[0]["class"], "generic");
    EXPECT_EQ(rows[0]["created"], 1700000000);
    EXPECT_EQ(rows[0]["parents"], json::array());
}

// `curl --data-binary @FILE` declares its body a form (application/x-www-form-urlencoded), and
// httplib on its own caps a form at 8 KiB and reads its text as parameters: the file must still
// be taken as it is. A real form (curl -F) is refused by name.
TEST_F(ServerTest, APublishSentAsCurlSendsItIsTheFileAsItIs) {
    const std::string file = effect_file(5) + "\n";
    ASSERT_GT(file.size(), 8192u);
    const httplib::Headers auth{{"Authorization", "Bearer " + ada_}};
    const auto r = client_->Post("/api/effects?title=Sparks", auth, file, "application/x-www-form-urlencoded");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
    const std::string id = body_json(r).value("id", "");
    const auto back = client_->Get("/api/effects/" + id);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->body, file);
    EXPECT_EQ(store_->record(id)->title, "Sparks");

    const httplib::MultipartFormDataItems form{{"file", file, "sparks.neatfx", "application/json"}};
    const auto f = client_->Post("/api/effects?title=Form", auth, form);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->status, 415) << f->body;
    EXPECT_NE(body_json(f).value("error", "").find("--data-binary"), std::string::npos) << f->body;
    EXPECT_EQ(store_->effect_count(), 1);
}

TEST_F(ServerTest, ListsNewestOrTopInPages) {
    const std::string a = publish(effect_file(1), "a");
    const std::string b = publish(effect_file(2), "b");
    const std::string c = publish(effect_file(3), "c");
    EXPECT_EQ(ids(body_json(client_->Get("/api/effects?sort=new&limit=2"))), (std::vector<std::string>{c, b}));
    EXPECT_EQ(ids(body_json(client_->Get("/api/effects?sort=new&limit=2&offset=2"))), (std::vector<std::string>{a}));
    ASSERT_EQ(rate(*client_, a, ada_, R"({"stars": 5})")->status, 200);
    ASSERT_EQ(rate(*client_, b, ada_, R"({"stars": 3})")->status, 200);
    EXPECT_EQ(ids(body_json(client_->Get("/api/effects?sort=top&limit=3"))), (std::vector<std::string>{a, b, c}));
    for (const char* bad : {"?sort=old", "?limit=0", "?limit=101", "?limit=abc", "?offset=-1", "?limit=99999999999"}) {
        const auto r = client_->Get(std::string("/api/effects") + bad);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 400) << bad;
        EXPECT_TRUE(body_json(r).contains("error")) << bad;
    }
}

// The gallery page is kept between writes, and each publish and rating remakes it before its
// answer: what was acknowledged is on the next page asked for.
TEST_F(ServerTest, TheGalleryPageShowsEachWriteAsSoonAsItIsAnswered) {
    const auto page = [this](const std::string& query) {
        const auto r = client_->Get("/" + query);
        EXPECT_TRUE(r && r->status == 200);
        return r ? r->body : "";
    };
    const std::string empty = page("");
    EXPECT_EQ(empty.find("Aurora"), std::string::npos);
    const std::string a = publish(effect_file(1), "Aurora");
    EXPECT_NE(page("").find("Aurora"), std::string::npos);
    EXPECT_EQ(page("?sort=top").find("Borealis"), std::string::npos);  // asked for before the write: kept, then remade
    publish(effect_file(2), "Borealis");
    EXPECT_NE(page("").find("Borealis"), std::string::npos);
    EXPECT_NE(page("?sort=top").find("Borealis"), std::string::npos);
    EXPECT_EQ(page("").find("4.0 of 5"), std::string::npos);
    ASSERT_EQ(rate(*client_, a, bob_, R"({"stars": 4})")->status, 200);
    EXPECT_NE(page("").find("4.0 of 5 (1 rating"), std::string::npos);
    EXPECT_EQ(page("?limit=1").find("Aurora"), std::string::npos);  // another page of the same sort
}

TEST_F(ServerTest, LineageOfACrossoverAndChildren) {
    const std::string a = publish(effect_file(1), "a");
    const std::string b = publish(effect_file(2), "b", "&parent=" + a);
    const std::string c = publish(effect_file(3), "c", "&parent=" + a);
    const std::string d = publish(effect_file(4), "d", "&parent=" + c + "&parent=" + b);
    const json line = body_json(client_->Get("/api/effects/" + d + "/lineage"));
    EXPECT_EQ(ids(line), (std::vector<std::string>{a, b, c}));
    const json rows = body_json(client_->Get("/api/effects?limit=1"));
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0]["parents"], (json{c, b}));
    EXPECT_EQ(ids(body_json(client_->Get("/api/effects/" + a + "/children"))), (std::vector<std::string>{b, c}));
    EXPECT_EQ(body_json(client_->Get("/api/effects/" + a + "/lineage")), json::array());
    EXPECT_EQ(client_->Get("/api/effects/00000000deadbeef/lineage")->status, 404);
    EXPECT_EQ(client_->Get("/api/effects/00000000deadbeef/children")->status, 404);
}

TEST_F(ServerTest, RatingsOnePerUserReplaced) {
    const std::string id = publish(effect_file(1));
    auto r = rate(*client_, id, ada_, R"({"stars": 5})");
    ASSERT_EQ(r->status, 200) << r->body;
    r = rate(*client_, id, bob_, R"({"stars": 2})");
    EXPECT_DOUBLE_EQ(body_json(r).value("rating", 0.0), 3.5);
    r = rate(*client_, id, ada_, R"({"stars": 1})");
    EXPECT_DOUBLE_EQ(body_json(r).value("rating", 0.0), 1.5);
    EXPECT_EQ(body_json(r).value("ratings", 0), 2);
    for (const char* bad : {R"({"stars": 0})", R"({"stars": 6})", R"({"stars": 2.5})", "{}", "stars=3", R"({"stars": 1e300})"}) {
        EXPECT_EQ(rate(*client_, id, ada_, bad)->status, 400) << bad;
    }
    EXPECT_EQ(rate(*client_, "00000000deadbeef", ada_, R"({"stars": 3})")->status, 404);
    EXPECT_EQ(rate(*client_, "..%2f..%2fx", ada_, R"({"stars": 3})")->status, 404);
    EXPECT_EQ(client_->Post("/api/effects/" + id + "/rating", R"({"stars": 3})", "application/json")->status, 401);
    EXPECT_EQ(store_->record(id)->ratings, 2);
}

TEST_F(ServerTest, PreviewIsAGifRenderedOnceThenCached) {
    const std::string id = publish(effect_file(5));
    const auto first = client_->Get("/api/effects/" + id + "/preview.gif");
    ASSERT_TRUE(first);
    ASSERT_EQ(first->status, 200) << first->body;
    EXPECT_EQ(first->get_header_value("Content-Type"), "image/gif");
    EXPECT_EQ(first->body.substr(0, 6), "GIF89a");
    EXPECT_EQ(first->body.back(), '\x3b');  // the GIF trailer
    EXPECT_EQ(first->get_header_value("X-Preview"), "rendered");
    const auto cached = dir_ / "data" / "previews" / (id + ".gif");
    ASSERT_TRUE(std::filesystem::exists(cached));
    const auto written = std::filesystem::last_write_time(cached);
    const auto second = client_->Get("/api/effects/" + id + "/preview.gif");
    ASSERT_TRUE(second);
    EXPECT_EQ(second->status, 200);
    EXPECT_EQ(second->get_header_value("X-Preview"), "cache");
    EXPECT_EQ(second->body, first->body);
    EXPECT_EQ(std::filesystem::last_write_time(cached), written);
    EXPECT_EQ(client_->Get("/api/effects/00000000deadbeef/preview.gif")->status, 404);
}

/// Previews slow enough (400 frames of 128x128: seconds) that other requests come in while one renders.
class SlowPreviewTest : public ServerTest {
protected:
    void configure(ServerOptions& o) override {
        o.preview.frames = 400;
        o.preview.size = 128;
        o.preview.max_waiting = 1;
    }
};

TEST_F(SlowPreviewTest, ARenderBlocksNoOtherRequestAndTooManyWaitingAre503) {
    const std::string slow = publish(effect_file(6), "slow");
    const std::string other = publish(effect_file(7), "other");
    std::atomic<bool> rendered{false};
    int status = 0;
    std::thread first([&] {
        httplib::Client c("127.0.0.1", port_);
        c.set_read_timeout(120);
        const auto r = c.Get("/api/effects/" + slow + "/preview.gif");
        status = r ? r->status : -1;
        rendered = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the render has been queued
    const auto list = client_->Get("/api/effects");  // answered while the GIF renders
    ASSERT_TRUE(list);
    EXPECT_EQ(list->status, 200);
    const auto busy = client_->Get("/api/effects/" + other + "/preview.gif");
    const bool still_rendering = !rendered;
    first.join();
    EXPECT_TRUE(still_rendering) << "the render ended before the other requests: this test needs a slower preview";
    ASSERT_TRUE(busy);
    EXPECT_EQ(busy->status, 503) << busy->body;
    EXPECT_EQ(busy->get_header_value("Retry-After"), "2");
    EXPECT_FALSE(body_json(busy).value("error", "").empty());
    EXPECT_EQ(status, 200);
}

}  // namespace
}  // namespace neatfx::server::testing
