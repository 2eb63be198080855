// io::write_file_atomic: the mode is 0666 (or the one asked for) less the umask (the old file's
// does not carry over),
// a replaced file is whole, and a failed write leaves the old file and no temporary behind.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "io/atomic_write.h"

namespace neatfx::io {
namespace {

namespace fs = std::filesystem;

struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::string name = "neatfx_atomic_";  // (built in steps: GCC 12 warns falsely on a + b + c)
        name += std::to_string(::getpid());
        name += '_';
        name += ::testing::UnitTest::GetInstance()->current_test_info()->name();
        path = fs::temp_directory_path() / name;
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() { fs::remove_all(path); }
    size_t entries() const { return size_t(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
};

int mode_of(const fs::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? int(st.st_mode & 07777) : -1;
}

std::string read_all(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// Writes a new and a replaced file under `mask`, asking for `asked`; both must get `mode`.
void expect_mode_under(mode_t mask, int mode, unsigned asked = 0666) {
    ScratchDir dir;
    const mode_t old_mask = ::umask(mask);
    const fs::path fresh = dir.path / "fresh.txt", replaced = dir.path / "replaced.txt";
    std::ofstream(replaced) << "old";
    fs::permissions(replaced, fs::perms(0640));
    const std::string a = write_file_atomic(fresh, "new", asked), b = write_file_atomic(replaced, "new", asked);
    ::umask(old_mask);
    ASSERT_EQ(a, "");
    ASSERT_EQ(b, "");
    EXPECT_EQ(mode_of(fresh), mode) << "umask 0" << std::oct << mask;
    EXPECT_EQ(mode_of(replaced), mode) << "umask 0" << std::oct << mask;
    EXPECT_EQ(read_all(replaced), "new");
    EXPECT_EQ(dir.entries(), 2u);  // no temporary left
}

TEST(AtomicWrite, ModeIs0644UnderUmask022) { expect_mode_under(022, 0644); }
TEST(AtomicWrite, ModeIs0600UnderUmask077) { expect_mode_under(077, 0600); }
TEST(AtomicWrite, ModeIs0664UnderUmask002) { expect_mode_under(002, 0664); }
// A secret's file (the editor's preferences hold a token): 0600 asked, never more under any umask.
TEST(AtomicWrite, Mode0600AskedIs0600UnderUmask022And002) {
    expect_mode_under(022, 0600, 0600);
    expect_mode_under(002, 0600, 0600);
}

TEST(AtomicWrite, AFailedWriteLeavesTheOldFileAndNoTemporary) {
    ScratchDir dir;
    EXPECT_NE(write_file_atomic(dir.path / "no" / "such" / "folder.txt", "x"), "");
    EXPECT_NE(write_file_atomic(dir.path, "x").find("folder"), std::string::npos);
    EXPECT_EQ(dir.entries(), 0u);
}

TEST(AtomicWrite, ManyThreadsWritingBesideEachOtherGetWholeFiles) {
    ScratchDir dir;
    const char* const names[] = {"f0.txt", "f1.txt", "f2.txt"};
    std::vector<std::jthread> threads;
    for (int t = 0; t < 8; ++t) {
        threads.emplace_back([&, t] {
            for (int k = 0; k < 20; ++k) {
                EXPECT_EQ(write_file_atomic(dir.path / names[k % 3], std::string(1000, char('a' + t))), "");
            }
        });
    }
    threads.clear();
    ASSERT_EQ(dir.entries(), 3u);  // the temporaries had distinct names and all went
    for (int k = 0; k < 3; ++k) {
        const std::string text = read_all(dir.path / names[k]);
        ASSERT_EQ(text.size(), 1000u);
        EXPECT_EQ(text, std::string(1000, text[0]));  // one writer's, whole
    }
}

}  // namespace
}  // namespace neatfx::io
