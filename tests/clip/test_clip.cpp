// clip/clip.h: a GIF, a folder of PNG frames and a flipbook sheet, written here with render's own
// writers, read back frame for frame; every bad clip (unreadable, no frames, absurd size, a
// sidecar that does not match its sheet) gets its ClipError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "render/gif.h"
#include "render/image.h"
#include "render/sheets.h"

namespace neatfx::clip {
namespace {

namespace fs = std::filesystem;

/// Frame k: black, with a 4x4 square of a pure colour at x = 2k.
render::Image frame(int k, int w = 24, int h = 12) {
    render::Image im(w, h, 0, 0, 0, 255);
    static const uint8_t colours[3][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    const uint8_t* c = colours[k % 3];
    for (int y = 4; y < 8; ++y)
        for (int x = 2 * k; x < 2 * k + 4; ++x) {
            uint8_t* p = im.pixel(x, y);
            p[0] = c[0], p[1] = c[1], p[2] = c[2];
        }
    return im;
}

class ClipTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("neatfx_clip_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    void write_bytes(const fs::path& p, const std::string& bytes) {
        std::ofstream(p, std::ios::binary) << bytes;
    }
    /// The ClipError read_clip(p) throws, "" when it throws none.
    std::string error_of(const fs::path& p) {
        try {
            read_clip(p);
        } catch (const ClipError& e) {
            return e.what();
        }
        return "";
    }
    /// A flipbook sheet of `frames` frames in a columns x rows grid, with its sidecar.
    fs::path write_flipbook(int columns, int rows, int frames) {
        render::Flipbook book;
        book.options.columns = columns;
        book.options.rows = rows;
        book.options.cell = 12;
        book.options.fps = 20.0;
        book.frames = frames;
        book.sheet = render::Image(columns * 12, rows * 12);
        for (int k = 0; k < frames; ++k) {
            const render::Image f = frame(k, 12, 12);
            for (int y = 0; y < 12; ++y)
                std::copy_n(f.pixel(0, y), 48, book.sheet.pixel((k % columns) * 12, (k / columns) * 12 + y));
        }
        const fs::path sheet = dir_ / "sheet.png";
        EXPECT_EQ(render::write_png(sheet, book.sheet), "");
        write_bytes(dir_ / "sheet.json", render::flipbook_json(book, "sheet.png").dump(2));
        return sheet;
    }
    fs::path dir_;
};

TEST_F(ClipTest, GifFramesComeBackPixelForPixel) {
    std::vector<render::Image> frames;
    for (int k = 0; k < 5; ++k) frames.push_back(frame(k));
    ASSERT_EQ(render::write_gif(dir_ / "a.gif", frames, 25.0), "");
    const Clip clip = read_clip(dir_ / "a.gif");
    ASSERT_EQ(clip.frames.size(), 5u);
    EXPECT_EQ(clip.width(), 24);
    EXPECT_EQ(clip.height(), 12);
    EXPECT_NEAR(clip.fps, 25.0, 0.01);  // from all the delays
    for (int k = 0; k < 5; ++k)  // pure colours: the palette holds them exactly
        EXPECT_EQ(clip.frames[size_t(k)].rgba, frames[size_t(k)].rgba) << "frame " << k;
}

TEST_F(ClipTest, FolderFramesAreSortedByName) {
    fs::create_directories(dir_ / "frames");
    for (int k : {2, 0, 1}) ASSERT_EQ(render::write_png(dir_ / "frames" / ("f" + std::to_string(k) + ".png"), frame(k)), "");
    write_bytes(dir_ / "frames" / "notes.txt", "not a frame");
    const Clip clip = read_clip(dir_ / "frames");
    ASSERT_EQ(clip.frames.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(clip.frames[size_t(k)].rgba, frame(k).rgba) << "frame " << k;
    EXPECT_EQ(clip.fps, 0.0);
}

TEST_F(ClipTest, FlipbookCellsInOrderAndOnlyTheSidecarsFrames) {
    const Clip clip = read_clip(write_flipbook(3, 2, 5));
    ASSERT_EQ(clip.frames.size(), 5u);
    EXPECT_EQ(clip.width(), 12);
    EXPECT_EQ(clip.fps, 20.0);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(clip.frames[size_t(k)].rgba, frame(k, 12, 12).rgba) << "frame " << k;
}

TEST_F(ClipTest, UnreadableFilesAreNamed) {
    EXPECT_NE(error_of(dir_ / "missing.gif").find("missing.gif: cannot read the GIF"), std::string::npos);
    write_bytes(dir_ / "short.gif", "GIF89a");  // giflib has no message for this one
    EXPECT_EQ(error_of(dir_ / "short.gif"), (dir_ / "short.gif").string() + ": cannot read the GIF (not a GIF, or cut short)");
    write_bytes(dir_ / "junk.gif", "GIF89a not really");
    EXPECT_NE(error_of(dir_ / "junk.gif").find("junk.gif: "), std::string::npos);
    EXPECT_NE(error_of(dir_ / "effect.neatfx").find("not a clip"), std::string::npos);
    EXPECT_FALSE(is_clip_path(dir_ / "effect.neatfx"));
    EXPECT_TRUE(is_clip_path(dir_ / "a.GIF"));
    EXPECT_TRUE(is_clip_path(dir_));
}

TEST_F(ClipTest, TruncatedGifIsRefused) {
    std::vector<render::Image> frames;
    for (int k = 0; k < 3; ++k) frames.push_back(frame(k));
    std::string error;
    const auto bytes = render::encode_gif(frames, 25.0, &error);
    ASSERT_TRUE(bytes) << error;
    write_bytes(dir_ / "cut.gif", bytes->substr(0, bytes->size() * 2 / 3));
    EXPECT_NE(error_of(dir_ / "cut.gif").find("cut.gif: "), std::string::npos);
}

/// A GIF header with a w x h screen, no colour table, then `body` and the trailer.
std::string gif_header(int w, int h, const std::string& body = "") {
    std::string s = "GIF89a";
    s += char(w & 255), s += char(w >> 8), s += char(h & 255), s += char(h >> 8);
    s += '\0', s += '\0', s += '\0';
    return s + body + ";";
}

TEST_F(ClipTest, EmptyAndAbsurdGifsAreRefused) {
    write_bytes(dir_ / "empty.gif", gif_header(16, 16));
    EXPECT_EQ(error_of(dir_ / "empty.gif"), (dir_ / "empty.gif").string() + ": the GIF has no frames");
    write_bytes(dir_ / "huge.gif", gif_header(65535, 65535));
    EXPECT_NE(error_of(dir_ / "huge.gif").find("frame size 65535x65535 is not in 1..4096"), std::string::npos);
    // A frame outside the screen (an image descriptor at 10,10 of 16x16 on a 16x16 screen),
    // refused before its image data is read.
    std::string desc = ",";
    for (int v : {10, 10, 16, 16}) desc += char(v), desc += '\0';
    desc += '\0';   // packed: no local colour table, not interlaced
    desc += '\2';   // the LZW minimum code size, read with the descriptor
    write_bytes(dir_ / "outside.gif", gif_header(16, 16, desc));
    EXPECT_NE(error_of(dir_ / "outside.gif").find("frame 1 lies outside the 16x16 screen"), std::string::npos)
        << error_of(dir_ / "outside.gif");
}

TEST_F(ClipTest, BadFoldersAreRefused) {
    fs::create_directories(dir_ / "none");
    write_bytes(dir_ / "none" / "a.txt", "x");
    EXPECT_EQ(error_of(dir_ / "none"), (dir_ / "none").string() + ": no .png frames in the folder");
    fs::create_directories(dir_ / "mixed");
    ASSERT_EQ(render::write_png(dir_ / "mixed" / "a.png", frame(0)), "");
    ASSERT_EQ(render::write_png(dir_ / "mixed" / "b.png", frame(0, 12, 12)), "");
    EXPECT_NE(error_of(dir_ / "mixed").find("b.png: 12x12, the first frame is 24x12"), std::string::npos);
    fs::create_directories(dir_ / "broken");
    write_bytes(dir_ / "broken" / "a.png", "not a png");
    EXPECT_NE(error_of(dir_ / "broken").find("a.png: "), std::string::npos);
    fs::create_directories(dir_ / "big");
    ASSERT_EQ(render::write_png(dir_ / "big" / "a.png", render::Image(4097, 1)), "");
    EXPECT_NE(error_of(dir_ / "big").find("frame size 4097x1 is not in 1..4096 on each side"), std::string::npos);
}

TEST_F(ClipTest, FlipbookSidecarMustMatchItsSheet) {
    const fs::path sheet = write_flipbook(3, 2, 5);
    auto with_sidecar = [&](const std::string& json) {
        write_bytes(dir_ / "sheet.json", json);
        return error_of(sheet);
    };
    const std::string good = render::flipbook_json(
        [] { render::Flipbook b; b.options.columns = 3; b.options.rows = 2; b.options.cell = 12; b.frames = 5; return b; }(),
        "sheet.png").dump();
    EXPECT_EQ(with_sidecar(good), "");
    EXPECT_NE(with_sidecar("{\"grid\": {\"columns\": 4, \"rows\": 2}, \"cell\": {\"width\": 12, \"height\": 12}, \"frames\": 5}")
                  .find("does not match its sidecar (4x2 cells of 12x12)"), std::string::npos);
    EXPECT_NE(with_sidecar("{\"grid\": {\"columns\": 3, \"rows\": 2}, \"cell\": {\"width\": 12, \"height\": 12}, \"frames\": 7}")
                  .find("frames: 7 do not fit a 3x2 grid"), std::string::npos);
    EXPECT_NE(with_sidecar("{\"grid\": {\"columns\": 3, \"rows\": 2}, \"cell\": {\"width\": 12, \"height\": 12}, \"frames\": 0}")
                  .find("frames: 0 is not in 1..4096"), std::string::npos);
    EXPECT_NE(with_sidecar("{\"grid\": {\"columns\": 3, \"rows\": 2}, \"cell\": {\"width\": 99999, \"height\": 12}, \"frames\": 5}")
                  .find("cell.width: 99999 is not in 1..4096"), std::string::npos);
    EXPECT_NE(with_sidecar("{\"grid\": {\"columns\": 3}, \"cell\": {\"width\": 12, \"height\": 12}, \"frames\": 5}")
                  .find("grid.rows: missing or not an integer"), std::string::npos);
    EXPECT_NE(with_sidecar("{\"grid\": {\"columns\": 64, \"rows\": 64}, \"cell\": {\"width\": 4096, \"height\": 4096}, \"frames\": 1000}")
                  .find("pixels a clip may have"), std::string::npos);
    EXPECT_NE(with_sidecar("not json").find("sheet.json: not a flipbook sidecar"), std::string::npos);
    fs::remove(dir_ / "sheet.json");
    EXPECT_NE(error_of(sheet).find("a flipbook sheet needs its sidecar"), std::string::npos);
    write_bytes(dir_ / "sheet.json", good);
    write_bytes(sheet, "not a png");
    EXPECT_NE(error_of(sheet).find("sheet.png: "), std::string::npos);
}

}  // namespace
}  // namespace neatfx::clip
