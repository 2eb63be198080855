/// app::list_folder: what the file browser shows of a folder.
#include "app/folder_listing.h"

#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

namespace neatfx::app {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("neatfx_listing_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void touch(const fs::path& p, const std::string& text = "{}") { std::ofstream(p) << text; }

std::vector<std::string> names(const FolderListing& l) {
    std::vector<std::string> out;
    for (const auto& e : l.entries) out.push_back(e.name + (e.folder ? "/" : ""));
    return out;
}

TEST(FolderListing, FoldersFirstThenEffectsByNameWithoutHiddenOrOtherFiles) {
    const fs::path d = fresh_dir("order");
    fs::create_directories(d / "smoke");
    fs::create_directories(d / "Fire");
    fs::create_directories(d / ".cache");
    touch(d / "campfire.neatfx", "{\"x\": 1}");
    touch(d / "Blue burst.neatfx");
    touch(d / "notes.txt");
    touch(d / ".hidden.neatfx");
    touch(d / "picture.png");
    const FolderListing l = list_folder(d, "");
    EXPECT_EQ(l.error, "");
    EXPECT_EQ(names(l), (std::vector<std::string>{"Fire/", "smoke/", "Blue burst.neatfx", "campfire.neatfx"}));
    EXPECT_EQ(l.entries[3].bytes, 8u);
    EXPECT_FALSE(l.truncated);
    fs::remove_all(d);
}

TEST(FolderListing, TheFilterMatchesAPartOfTheNameInAnyCase) {
    const fs::path d = fresh_dir("filter");
    fs::create_directories(d / "FIREWORKS");
    touch(d / "campfire.neatfx");
    touch(d / "smoke.neatfx");
    EXPECT_EQ(names(list_folder(d, "Fire")), (std::vector<std::string>{"FIREWORKS/", "campfire.neatfx"}));
    EXPECT_TRUE(list_folder(d, "zzz").entries.empty());
    fs::remove_all(d);
}

TEST(FolderListing, AMissingFolderSaysWhyAndAHugeOneIsCut) {
    const FolderListing missing = list_folder("/nonexistent/neatfx/folder", "");
    EXPECT_NE(missing.error.find("/nonexistent/neatfx/folder"), std::string::npos) << missing.error;
    EXPECT_TRUE(missing.entries.empty());
    const fs::path d = fresh_dir("huge");
    for (size_t i = 0; i < kMaxListed + 5; ++i) touch(d / ("e" + std::to_string(i) + ".neatfx"));
    const FolderListing l = list_folder(d, "");
    EXPECT_TRUE(l.truncated);
    EXPECT_EQ(l.entries.size(), kMaxListed);
    fs::remove_all(d);
}

}  // namespace
}  // namespace neatfx::app
