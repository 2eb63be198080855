// The editor's session on disk (iec/session_autosave.h): a new one is written at once, a file that
// does not load is kept as .bad (never overwritten), a change is written, a failing disk is retried
// every two seconds of the injected clock, and at exit at once.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "iec/session_autosave.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

using testing::read_text;

void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(SessionAutosave, ANewSessionIsWrittenAtOnceAndReopensAsItWas) {
    const auto dir = testing::temp_dir("autosave_open");
    const auto path = dir / "sub" / "session.json";
    double now = 0;
    {
        SessionAutosave disk(path, [&] { return now; });
        SessionAutosave::Opened o = disk.open([] { return Session(3); });
        EXPECT_FALSE(o.error) << o.message;
        EXPECT_FALSE(o.session.dirty());
        ASSERT_TRUE(std::filesystem::exists(path));
        o.session.select(2);
        ASSERT_EQ(o.session.new_generation(), "");
        EXPECT_EQ(disk.tick(o.session), "");
        EXPECT_EQ(disk.finish(), "");
    }
    SessionAutosave disk(path, [&] { return now; });
    const SessionAutosave::Opened again = disk.open([] { return Session(99); });
    EXPECT_FALSE(again.error);
    EXPECT_EQ(again.message, "Reopened " + path.string());
    EXPECT_EQ(again.session.generation_count(), 2);
    EXPECT_EQ(again.session.generation(1).bred_from, std::vector<int>{2});
    std::filesystem::remove_all(dir);
}

TEST(SessionAutosave, AFileThatDoesNotLoadIsKeptBesideItAndNeverOverwritten) {
    const auto dir = testing::temp_dir("autosave_bad");
    const auto path = dir / "session.json";
    double now = 0;
    for (const char* bad : {"{ not json", "{\"format\": 7}"}) {
        write_text(path, bad);
        SessionAutosave disk(path, [&] { return now; });
        const SessionAutosave::Opened o = disk.open([] { return Session(4); });
        EXPECT_TRUE(o.error);
        EXPECT_NE(o.message.find("session.json"), std::string::npos) << o.message;
        EXPECT_NE(o.message.find("started a new session"), std::string::npos) << o.message;
        EXPECT_EQ(o.session.generation_count(), 1);
        EXPECT_EQ(disk.path(), path);
    }
    EXPECT_EQ(read_text(dir / "session.json.bad"), "{ not json");
    EXPECT_EQ(read_text(dir / "session.json.bad1"), "{\"format\": 7}");
    EXPECT_NO_THROW(load_session(path));  // the new session took its place
    std::filesystem::remove_all(dir);
}

TEST(SessionAutosave, AFailingDiskIsRetriedEveryTwoSecondsAndAtExitAtOnce) {
    const auto dir = testing::temp_dir("autosave_retry");
    const auto path = dir / "session.json";
    double now = 0;
    SessionAutosave disk(path, [&] { return now; });
    SessionAutosave::Opened o = disk.open([] { return Session(5); });
    ASSERT_FALSE(o.error) << o.message;
    Session& s = o.session;
    const auto block = [&] {  // a folder in the way: the rename cannot replace it
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path / "inside");
    };
    block();
    ASSERT_EQ(s.reset(), "");
    now = 10.0;
    EXPECT_EQ(disk.tick(s), "");  // queued
    disk.flush();
    now = 10.5;
    const std::string failed = disk.tick(s);
    EXPECT_NE(failed.find("autosave failed"), std::string::npos) << failed;
    EXPECT_NE(failed.find("session.json"), std::string::npos) << failed;
    std::filesystem::remove_all(path);  // the disk is back
    now = 12.0;
    EXPECT_EQ(disk.tick(s), "");  // 1.5 s after the failure: not yet
    disk.flush();
    EXPECT_FALSE(std::filesystem::exists(path));
    now = 12.6;
    EXPECT_EQ(disk.tick(s), "");  // retried although nothing changed since
    disk.flush();
    ASSERT_TRUE(std::filesystem::is_regular_file(path));
    EXPECT_EQ(load_session(path).generation_count(), 2);

    block();
    ASSERT_EQ(s.reset(), "");
    now = 20.0;
    EXPECT_EQ(disk.tick(s), "");
    disk.flush();
    now = 20.1;
    EXPECT_NE(disk.tick(s), "");  // the failure, and no retry yet...
    std::filesystem::remove_all(path);
    EXPECT_EQ(disk.tick(s, /*at_exit=*/true), "");  // ...but at exit at once
    EXPECT_EQ(disk.finish(), "");
    EXPECT_EQ(load_session(path).generation_count(), 3);
    std::filesystem::remove_all(dir);
}

TEST(SessionAutosave, KeepBadNeverReplacesAnEarlierBadFile) {
    const auto dir = testing::temp_dir("autosave_keep_bad");
    const auto path = dir / "s.json";
    for (int k = 0; k < 3; ++k) {
        write_text(path, "bad " + std::to_string(k));
        const auto kept = keep_bad(path);
        EXPECT_EQ(kept.filename().string(), k == 0 ? "s.json.bad" : "s.json.bad" + std::to_string(k));
        EXPECT_EQ(read_text(kept), "bad " + std::to_string(k));
        EXPECT_FALSE(std::filesystem::exists(path));
    }
    EXPECT_EQ(keep_bad(dir / "missing.json"), std::filesystem::path());
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace neatfx::iec
