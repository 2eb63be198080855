// kill -9 during publishing: `neatfx serve` on SQLite is killed ten times while a client
// publishes in a loop; after a restart the database passes PRAGMA integrity_check and every
// publish the server acknowledged (201) is there, byte for byte. Then SIGTERM stops it cleanly.
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/effect_file.h"
#include "neat/random.h"
#include "tests/server/server_fixture.h"

extern char** environ;

namespace neatfx::server::testing {
namespace {

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A running `neatfx serve`, its port read from its first line.
struct ServeProcess {
    pid_t pid = -1;
    int port = -1;
};

ServeProcess start_server(const std::string& bin, const std::string& db, const std::filesystem::path& dir, int round) {
    ServeProcess p;
    const std::string log = (dir / ("serve-" + std::to_string(round) + ".log")).string();
    const std::string data = (dir / "data").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> args{bin, "serve", "--db", db, "--port", "0", "--data", data, "--threads", "4"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawn(&p.pid, bin.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return {};
    const std::string marker = "listening on http://127.0.0.1:";
    for (int i = 0; i < 400; ++i) {  // up to 20 s
        const std::string text = read_text(log);
        if (const auto at = text.find(marker); at != std::string::npos) {
            p.port = std::atoi(text.c_str() + at + marker.size());
            return p;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return p;
}

TEST(Crash, KillNineDuringPublishLosesNothingAcknowledged) {
    const char* bin = std::getenv("NEATFX_BIN");
    ASSERT_NE(bin, nullptr) << "set NEATFX_BIN to the neatfx binary";
    const auto dir = std::filesystem::temp_directory_path() / ("neatfx-crash-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "gallery.sqlite").string();
    const std::string db = "sqlite:" + path;
    std::string token;
    {
        const auto store = gallery::open_repository(db);
        token = store->add_user("crash");
    }
    std::vector<evo::EffectAsset> bases;
    for (uint64_t s = 1; s <= 4; ++s) bases.push_back(io::effect_from_text(effect_file(s)));

    std::mutex mutex;
    std::vector<std::pair<std::string, std::string>> acked;
    int64_t serial = 0;
    Rng rng(2024);
    for (int round = 0; round < 10; ++round) {
        const ServeProcess server = start_server(bin, db, dir, round);
        ASSERT_GT(server.port, 0) << "round " << round << ": " << read_text(dir / ("serve-" + std::to_string(round) + ".log"));
        std::atomic<bool> dead{false};
        std::atomic<int> this_round{0};
        std::thread publisher([&] {
            httplib::Client c("127.0.0.1", server.port);
            c.set_read_timeout(10);
            const httplib::Headers auth{{"Authorization", "Bearer " + token}};
            while (!dead) {
                evo::EffectAsset a = bases[static_cast<size_t>(serial) % bases.size()];
                a.metadata.notes = "crash test publish " + std::to_string(serial++);
                const std::string bytes = io::effect_to_text(a);
                const auto r = c.Post("/api/effects?title=crash", auth, bytes, "application/json");
                if (r && r->status == 201) {
                    std::lock_guard lock(mutex);
                    acked.emplace_back(nlohmann::json::parse(r->body)["id"].get<std::string>(), bytes);
                    ++this_round;
                }
            }
        });
        std::this_thread::sleep_for(std::chrono::milliseconds(200 + rng.below(300)));
        ASSERT_EQ(kill(server.pid, SIGKILL), 0);
        int status = 0;
        waitpid(server.pid, &status, 0);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
        dead = true;
        publisher.join();
        EXPECT_GT(this_round.load(), 0) << "round " << round << " published nothing before the kill";
    }

    // The file itself: intact.
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
    sqlite3_stmt* check = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(raw, "PRAGMA integrity_check", -1, &check, nullptr), SQLITE_OK);
    ASSERT_EQ(sqlite3_step(check), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(check, 0)), "ok");
    sqlite3_finalize(check);
    sqlite3_close(raw);

    // Every acknowledged publish, through a restarted server.
    const ServeProcess server = start_server(bin, db, dir, 10);
    ASSERT_GT(server.port, 0);
    httplib::Client c("127.0.0.1", server.port);
    int identical = 0;
    for (const auto& [id, bytes] : acked) {
        const auto r = c.Get("/api/effects/" + id);
        if (r && r->status == 200 && r->body == bytes) ++identical;
    }
    EXPECT_EQ(identical, static_cast<int>(acked.size()));
    std::printf("kill -9 x10: %zu acknowledged publishes, %d read back byte-identical\n", acked.size(), identical);
    ASSERT_EQ(kill(server.pid, SIGTERM), 0);
    int status = 0;
    waitpid(server.pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
    EXPECT_NE(read_text(dir / "serve-10.log").find("neatfx serve: stopped"), std::string::npos);
    EXPECT_GE(gallery::open_repository(db)->effect_count(), static_cast<int64_t>(acked.size()));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace neatfx::server::testing
