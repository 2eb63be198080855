#include "render/gif.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <gif_lib.h>

#include "io/atomic_write.h"

namespace neatfx::render {

namespace {

constexpr int kBits = 6;                   // histogram / lookup precision per channel
constexpr int kLevels = 1 << kBits;        // 64
constexpr int kBins = kLevels * kLevels * kLevels;

int bin_of(int r, int g, int b) {
    return ((r >> (8 - kBits)) << (2 * kBits)) | ((g >> (8 - kBits)) << kBits) | (b >> (8 - kBits));
}

struct Bin {
    uint64_t count = 0;
    uint64_t sum[3] = {0, 0, 0};
};

struct Box {
    std::vector<int> bins;  // non-empty bin indices
    uint64_t count = 0;
    int lo[3], hi[3];
    void bounds() {
        for (int c = 0; c < 3; ++c) lo[c] = kLevels, hi[c] = -1;
        count = 0;
        for (int b : bins) {
            const int v[3] = {b >> (2 * kBits), (b >> kBits) & (kLevels - 1), b & (kLevels - 1)};
            for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], v[c]), hi[c] = std::max(hi[c], v[c]);
        }
    }
    int longest() const {
        int best = 0;
        for (int c = 1; c < 3; ++c) {
            if (hi[c] - lo[c] > hi[best] - lo[best]) best = c;
        }
        return best;
    }
};

int channel(int bin, int c) {
    return c == 0 ? bin >> (2 * kBits) : c == 1 ? (bin >> kBits) & (kLevels - 1) : bin & (kLevels - 1);
}

// 8x8 Bayer matrix, values 0..63.
constexpr std::array<uint8_t, 64> kBayer = {
    0,  32, 8,  40, 2,  34, 10, 42, 48, 16, 56, 24, 50, 18, 58, 26, 12, 44, 4,  36, 14, 46,
    6,  38, 60, 28, 52, 20, 62, 30, 54, 22, 3,  35, 11, 43, 1,  33, 9,  41, 51, 19, 59, 27,
    49, 17, 57, 25, 15, 47, 7,  39, 13, 45, 5,  37, 63, 31, 55, 23, 61, 29, 53, 21};

}  // namespace

std::vector<uint8_t> median_cut_palette(std::span<const Image> frames, int colours) {
    colours = std::clamp(colours, 2, 256);
    std::vector<Bin> hist(kBins);
    for (const Image& f : frames) {
        for (size_t i = 0; i + 3 < f.rgba.size(); i += 4) {
            Bin& b = hist[size_t(bin_of(f.rgba[i], f.rgba[i + 1], f.rgba[i + 2]))];
            ++b.count;
            for (int c = 0; c < 3; ++c) b.sum[c] += f.rgba[i + size_t(c)];
        }
    }
    std::vector<Box> boxes(1);
    for (int b = 0; b < kBins; ++b) {
        if (hist[size_t(b)].count) boxes[0].bins.push_back(b);
    }
    if (boxes[0].bins.empty()) boxes[0].bins.push_back(0);
    boxes[0].bounds();
    for (int b : boxes[0].bins) boxes[0].count += hist[size_t(b)].count;
    while (int(boxes.size()) < colours) {
        // Split the box with the most pixels times its extent (ties: the first, deterministic).
        int pick = -1;
        double best = 0.0;
        for (size_t i = 0; i < boxes.size(); ++i) {
            const Box& bx = boxes[i];
            if (bx.bins.size() < 2) continue;
            const int c = bx.longest();
            const double score = double(bx.count) * double(bx.hi[c] - bx.lo[c] + 1);
            if (score > best) best = score, pick = int(i);
        }
        if (pick < 0) break;
        Box& bx = boxes[size_t(pick)];
        const int c = bx.longest();
        std::stable_sort(bx.bins.begin(), bx.bins.end(),
                         [c](int a, int b) { return channel(a, c) < channel(b, c); });
        uint64_t half = 0, total = 0;
        for (int b : bx.bins) total += hist[size_t(b)].count;
        size_t cut = 1;
        for (size_t i = 0; i + 1 < bx.bins.size(); ++i) {
            half += hist[size_t(bx.bins[i])].count;
            cut = i + 1;
            if (half * 2 >= total) break;
        }
        Box other;
        other.bins.assign(bx.bins.begin() + std::ptrdiff_t(cut), bx.bins.end());
        bx.bins.resize(cut);
        for (Box* b : {&bx, &other}) {
            b->bounds();
            for (int i : b->bins) b->count += hist[size_t(i)].count;
        }
        boxes.push_back(std::move(other));
    }
    std::vector<uint8_t> palette;
    for (const Box& bx : boxes) {
        uint64_t n = 0, s[3] = {0, 0, 0};
        for (int b : bx.bins) {
            n += hist[size_t(b)].count;
            for (int c = 0; c < 3; ++c) s[c] += hist[size_t(b)].sum[c];
        }
        for (int c = 0; c < 3; ++c) palette.push_back(n ? uint8_t((s[c] + n / 2) / n) : 0);
    }
    return palette;
}

namespace {

/// giflib's output function: appends to the std::string in UserData.
int append_bytes(GifFileType* gif, const GifByteType* data, int size) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), size_t(size));
    return size;
}

}  // namespace

std::optional<std::string> encode_gif(std::span<const Image> frames, double fps,
                                      std::string* error,
                                      const std::function<void(int, int)>& progress,
                                      std::stop_token cancel) {
    auto refuse = [&](std::string message) -> std::optional<std::string> {
        if (error != nullptr) *error = std::move(message);
        return std::nullopt;
    };
    if (frames.empty()) return refuse("no frames to write");
    if (!(fps > 0.0) || fps > kMaxGifFps) return refuse("GIF fps must be in (0, 50]");
    const int w = frames[0].width, h = frames[0].height;
    for (const Image& f : frames) {
        if (f.width != w || f.height != h || f.empty()) return refuse("frames differ in size");
    }
    if (w > 65535 || h > 65535) return refuse("too large for a GIF");

    const std::vector<uint8_t> palette = median_cut_palette(frames, 256);
    const int entries = int(palette.size() / 3);
    int map_size = 2;
    while (map_size < entries) map_size *= 2;
    ColorMapObject* map = GifMakeMapObject(map_size, nullptr);
    if (map == nullptr) return refuse("out of memory");
    for (int i = 0; i < map_size; ++i) {
        const int j = std::min(i, entries - 1);
        map->Colors[i] = {palette[size_t(j) * 3], palette[size_t(j) * 3 + 1], palette[size_t(j) * 3 + 2]};
    }

    std::string bytes;
    int gif_error = 0;
    GifFileType* gif = EGifOpen(&bytes, &append_bytes, &gif_error);
    if (gif == nullptr) {
        GifFreeMapObject(map);
        return refuse(std::string("cannot start the GIF (") + GifErrorString(gif_error) + ")");
    }
    auto fail = [&](const char* what) {
        int close_error = 0;
        EGifCloseFile(gif, &close_error);
        GifFreeMapObject(map);
        return refuse(what);
    };
    EGifSetGifVersion(gif, true);
    if (EGifPutScreenDesc(gif, w, h, 8, 0, map) != GIF_OK) return fail("cannot write the header");
    static const GifByteType kNetscape[] = "NETSCAPE2.0";
    static const GifByteType kLoop[] = {1, 0, 0};  // loop forever
    if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(gif, 11, kNetscape) != GIF_OK ||
        EGifPutExtensionBlock(gif, 3, kLoop) != GIF_OK || EGifPutExtensionTrailer(gif) != GIF_OK) {
        return fail("cannot write the loop extension");
    }

    // Nearest palette entry per 6-bit colour cell, filled on demand.
    std::vector<int16_t> lut(kBins, -1);
    auto nearest = [&](int r, int g, int b) {
        const int key = bin_of(r, g, b);
        int16_t& slot = lut[size_t(key)];
        if (slot >= 0) return uint8_t(slot);
        const int cr = channel(key, 0) * 4 + 2, cg = channel(key, 1) * 4 + 2, cb = channel(key, 2) * 4 + 2;
        int best = 0, best_d = std::numeric_limits<int>::max();
        for (int i = 0; i < entries; ++i) {
            const int dr = cr - palette[size_t(i) * 3], dg = cg - palette[size_t(i) * 3 + 1],
                      db = cb - palette[size_t(i) * 3 + 2];
            const int d = 3 * dr * dr + 4 * dg * dg + 2 * db * db;  // rough perceptual weights
            if (d < best_d) best_d = d, best = i;
        }
        slot = int16_t(best);
        return uint8_t(best);
    };

    std::vector<GifPixelType> line(static_cast<size_t>(w));
    const int total = int(frames.size());
    for (int k = 0; k < total; ++k) {
        if (cancel.stop_requested()) return fail("cancelled");
        GraphicsControlBlock gcb{};
        gcb.DisposalMode = DISPOSE_DO_NOT;
        gcb.UserInputFlag = false;
        gcb.TransparentColor = NO_TRANSPARENT_COLOR;
        gcb.DelayTime = int(std::lround((k + 1) * 100.0 / fps) - std::lround(k * 100.0 / fps));
        GifByteType ext[4];
        EGifGCBToExtension(&gcb, ext);
        if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) != GIF_OK ||
            EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) != GIF_OK) {
            return fail("cannot write a frame header");
        }
        const Image& f = frames[size_t(k)];
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const uint8_t* p = f.pixel(x, y);
                const int d = (int(kBayer[size_t((y & 7) * 8 + (x & 7))]) - 32) * 6 / 64;  // +-3
                line[size_t(x)] = nearest(std::clamp(p[0] + d, 0, 255), std::clamp(p[1] + d, 0, 255),
                                          std::clamp(p[2] + d, 0, 255));
            }
            if (EGifPutLine(gif, line.data(), w) != GIF_OK) return fail("cannot encode pixels (out of memory?)");
        }
        if (progress) progress(k + 1, total);
    }
    GifFreeMapObject(map);
    if (EGifCloseFile(gif, &gif_error) != GIF_OK) {
        return refuse(std::string("cannot finish the GIF (") + GifErrorString(gif_error) + ")");
    }
    return bytes;
}

std::string write_gif(const std::filesystem::path& path, std::span<const Image> frames,
                      double fps, const std::function<void(int, int)>& progress) {
    std::string error;
    const std::optional<std::string> bytes = encode_gif(frames, fps, &error, progress);
    if (!bytes) return path.string() + ": " + error;
    return io::write_file_atomic(path, *bytes);
}

}  // namespace neatfx::render
