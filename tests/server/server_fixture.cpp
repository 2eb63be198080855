// The API tests' server (server_fixture.h).
#include "tests/server/server_fixture.h"

#include <unistd.h>

#include "evo/variation.h"
#include "io/effect_file.h"

namespace neatfx::server::testing {

std::string effect_file(uint64_t seed) {
    const auto cls = fx::EffectClass::Generic;
    return io::effect_to_text(evo::editor_reset(cls, fx::default_settings(cls), {}, 1, seed)[0]);
}

void ServerTest::SetUp() {
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("neatfx-api-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = gallery::open_repository("sqlite:" + (dir_ / "gallery.sqlite").string(), 7);
    ada_ = store_->add_user("ada");
    bob_ = store_->add_user("bob");
    ServerOptions o;
    o.data = dir_ / "data";
    o.threads = 8;
    o.writes_per_second = 1.0;
    o.write_burst = 20.0;
    o.clock = [this] { return clock_.load(); };
    o.now = [] { return int64_t{1700000000}; };
    o.preview.size = 64;
    o.preview.frames = 8;
    o.preview.warmup = 0.5;
    configure(o);
    server_ = std::make_unique<GalleryServer>(*store_, o);
    port_ = server_->bind("127.0.0.1", 0);
    ASSERT_GT(port_, 0);
    serving_ = std::thread([this] { server_->run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(60);
}

void ServerTest::TearDown() {
    client_.reset();
    if (server_) server_->stop();
    if (serving_.joinable()) serving_.join();
    server_.reset();
    store_.reset();
    std::filesystem::remove_all(dir_);
}

httplib::Result ServerTest::post(const std::string& body, const std::string& query, const std::string& token) {
    httplib::Headers headers;
    if (!token.empty()) headers.emplace("Authorization", "Bearer " + token);
    return client_->Post("/api/effects" + query, headers, body, "application/json");
}

std::string ServerTest::publish(const std::string& body, const std::string& title, const std::string& parents) {
    const auto r = post(body, httplib::append_query_params("", {{"title", title}}) + parents, ada_);
    EXPECT_TRUE(r);
    if (!r) return "";
    EXPECT_EQ(r->status, 201) << r->body;
    const auto j = nlohmann::json::parse(r->body, nullptr, false);
    return j.is_object() ? j.value("id", "") : "";
}

}  // namespace neatfx::server::testing
