// The autosave writer (iec/autosave.h): the newest text wins, flush and the destructor finish
// what is queued, a failed write is reported once and names the file.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "iec/autosave.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

using testing::read_text;

TEST(AutosaveWriter, TheNewestTextIsOnDiskWhenTheWriterIsDestroyed) {
    const auto dir = testing::temp_dir("autosave_newest");
    const auto path = dir / "session.json";
    {
        AutosaveWriter writer;
        for (int i = 0; i < 50; ++i) writer.save(path, "revision " + std::to_string(i) + "\n");
    }  // no flush: the destructor writes what is queued
    EXPECT_EQ(read_text(path), "revision 49\n");
    std::filesystem::remove_all(dir);
}

TEST(AutosaveWriter, FlushReturnsOnceTheFileHoldsTheText) {
    const auto dir = testing::temp_dir("autosave_flush");
    const auto path = dir / "session.json";
    AutosaveWriter writer;
    const std::string big(3u << 20, 'x');  // 3 MiB: the write takes a moment
    writer.save(path, big);
    writer.flush();
    EXPECT_EQ(std::filesystem::file_size(path), big.size());
    EXPECT_EQ(writer.take_error(), "");
    EXPECT_GE(writer.writes(), 1u);
    std::filesystem::remove_all(dir);
}

TEST(AutosaveWriter, AFailedWriteIsReportedOnceWithThePathAndTheOldFileStays) {
    const auto dir = testing::temp_dir("autosave_fail");
    const auto good = dir / "session.json";
    AutosaveWriter writer;
    writer.save(good, "first\n");
    writer.flush();
    // A folder in the way of the file's name: the rename cannot replace it.
    const auto blocked = dir / "blocked.json";
    std::filesystem::create_directories(blocked / "inside");
    writer.save(blocked, "second\n");
    writer.flush();
    const std::string err = writer.take_error();
    EXPECT_NE(err.find("blocked.json"), std::string::npos) << err;
    EXPECT_EQ(writer.take_error(), "");  // once
    EXPECT_TRUE(std::filesystem::is_directory(blocked));
    EXPECT_EQ(read_text(good), "first\n");
    // The writer goes on working after a failure.
    writer.save(good, "third\n");
    writer.flush();
    EXPECT_EQ(writer.take_error(), "");
    EXPECT_EQ(read_text(good), "third\n");
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace neatfx::iec
