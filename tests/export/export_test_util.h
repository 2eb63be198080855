// Shared by the export tests: a scratch folder per test, small requests, the files a folder
// holds, a file's mode and bytes, a GIF's frame count, and an RAII umask.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gif_lib.h>
#include <gtest/gtest.h>

#include "export/export.h"
#include "fx/effect.h"
#include "neat/random.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::exports::test {

/// An empty folder named after the running test (removed and made again).
inline std::filesystem::path scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto dir = std::filesystem::temp_directory_path() /
                     ("neatfx_export_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                      std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// A generic effect that shows something at small sizes.
inline fx::CheckedEffect test_effect(uint64_t seed = 5) {
    Rng rng(seed);
    fx::Effect e = neatfx::fixtures::minimal_effect(fx::EffectClass::Generic, rng).edit();
    e.settings.particle_size = 0.4f;
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

/// A small request of `kind` writing `name` in `dir`: 48x48 pixels (flipbook: 3x2 cells of 24),
/// no MSAA, 1 s of warm-up, 5 GIF frames at 20 fps.
inline Request small_request(Kind kind, const std::filesystem::path& dir, const std::string& name) {
    Request r;
    r.kind = kind;
    r.output = dir / name;
    r.frame.width = r.frame.height = 48;
    r.frame.samples = 0;
    r.flipbook.warmup = 1.0;
    r.frames = 5;
    r.flipbook.fps = 20.0;
    r.flipbook.columns = 3;
    r.flipbook.rows = 2;
    r.flipbook.cell = 24;
    return r;
}

/// The names of every entry in `dir` (hidden ones too: a leftover temporary file shows).
inline std::set<std::string> entries(const std::filesystem::path& dir) {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
}

/// The permission bits of `path` (e.g. 0644), or -1 when it does not exist.
inline int mode_of(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return -1;
    return int(st.st_mode & 07777);
}

inline std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

/// Frames in the GIF at `path` (-1 when it does not decode); its size in *w, *h.
inline int gif_frames(const std::filesystem::path& path, int* w = nullptr, int* h = nullptr) {
    int err = 0;
    GifFileType* gif = DGifOpenFileName(path.c_str(), &err);
    if (gif == nullptr) return -1;
    const int n = DGifSlurp(gif) == GIF_OK ? gif->ImageCount : -1;
    if (w != nullptr) *w = gif->SWidth;
    if (h != nullptr) *h = gif->SHeight;
    DGifCloseFile(gif, &err);
    return n;
}

/// Sets the process umask for the scope of the object.
class ScopedUmask {
public:
    explicit ScopedUmask(mode_t mask) : old_(::umask(mask)) {}
    ~ScopedUmask() { ::umask(old_); }
    ScopedUmask(const ScopedUmask&) = delete;
    ScopedUmask& operator=(const ScopedUmask&) = delete;

private:
    mode_t old_;
};

}  // namespace neatfx::exports::test
