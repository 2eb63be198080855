#include "clip/clip.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <memory>
#include <string>

#include <gif_lib.h>
#include <nlohmann/json.hpp>

namespace neatfx::clip {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& why) {
    throw ClipError(path.string() + ": " + why);
}

/// Refuses a frame size out of range, or `frames` frames of it over kMaxPixels.
void check_size(const std::filesystem::path& path, int w, int h, size_t frames) {
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
        refuse(path, "frame size " + std::to_string(w) + "x" + std::to_string(h) + " is not in 1.." +
                         std::to_string(kMaxSide) + " on each side");
    if (frames > size_t(kMaxFrames))
        refuse(path, "more than " + std::to_string(kMaxFrames) + " frames");
    if (size_t(w) * size_t(h) * frames > kMaxPixels)
        refuse(path, std::to_string(frames) + " frames of " + std::to_string(w) + "x" + std::to_string(h) +
                         " are more than the " + std::to_string(kMaxPixels) + " pixels a clip may have");
}

/// giflib's message for `code` (it has none for some failures, a header cut short among them).
std::string gif_error(int code) {
    const char* why = GifErrorString(code);
    return why ? why : "not a GIF, or cut short";
}

struct GifCloser {
    void operator()(GifFileType* gif) const {
        int err = 0;
        DGifCloseFile(gif, &err);
    }
};

/// Draws the image just described into `canvas` (its rows, de-interlaced; the transparent index
/// and indices past the colour table leave the canvas as it was).
void draw_gif_image(GifFileType* gif, const ColorMapObject& cmap, int transparent,
                    render::Image& canvas, const std::filesystem::path& path) {
    const GifImageDesc& d = gif->Image;
    std::vector<GifPixelType> line(size_t(d.Width));
    std::vector<int> rows;
    rows.reserve(size_t(d.Height));
    if (d.Interlace) {
        for (int pass = 0; pass < 4; ++pass) {
            static constexpr int start[4] = {0, 4, 2, 1}, step[4] = {8, 8, 4, 2};
            for (int y = start[pass]; y < d.Height; y += step[pass]) rows.push_back(y);
        }
    } else {
        for (int y = 0; y < d.Height; ++y) rows.push_back(y);
    }
    for (int y : rows) {
        if (DGifGetLine(gif, line.data(), d.Width) == GIF_ERROR)
            refuse(path, "truncated or corrupt image data (" + gif_error(gif->Error) + ")");
        for (int x = 0; x < d.Width; ++x) {
            const int index = line[size_t(x)];
            if (index == transparent || index >= cmap.ColorCount) continue;
            const GifColorType& c = cmap.Colors[index];
            uint8_t* p = canvas.pixel(d.Left + x, d.Top + y);
            p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue, p[3] = 255;
        }
    }
}

}  // namespace

bool is_clip_path(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return true;
    const std::string ext = lower_extension(path);
    return ext == ".gif" || ext == ".png";
}

Clip read_clip(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return read_frame_folder(path);
    const std::string ext = lower_extension(path);
    if (ext == ".gif") return read_gif(path);
    if (ext == ".png") return read_flipbook(path);
    refuse(path, "not a clip (give a .gif, a flipbook .png with its .json sidecar, or a folder of .png frames)");
}

Clip read_gif(const std::filesystem::path& path) {
    int err = 0;
    std::unique_ptr<GifFileType, GifCloser> gif(DGifOpenFileName(path.string().c_str(), &err));
    if (!gif) refuse(path, "cannot read the GIF (" + gif_error(err) + ")");
    const int w = gif->SWidth, h = gif->SHeight;
    check_size(path, w, h, 1);
    Clip clip;
    render::Image canvas(w, h);
    GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
    long delay_cs = 0;  ///< the frames' delays, centiseconds (a writer may spread them unevenly)
    for (;;) {
        GifRecordType type = UNDEFINED_RECORD_TYPE;
        if (DGifGetRecordType(gif.get(), &type) == GIF_ERROR)
            refuse(path, "corrupt GIF (" + gif_error(gif->Error) + ")");
        if (type == TERMINATE_RECORD_TYPE) break;
        if (type == EXTENSION_RECORD_TYPE) {
            int code = 0;
            GifByteType* ext = nullptr;
            if (DGifGetExtension(gif.get(), &code, &ext) == GIF_ERROR)
                refuse(path, "corrupt GIF extension (" + gif_error(gif->Error) + ")");
            if (code == GRAPHICS_EXT_FUNC_CODE && ext != nullptr && ext[0] >= 4)
                DGifExtensionToGCB(ext[0], ext + 1, &gcb);
            while (ext != nullptr)
                if (DGifGetExtensionNext(gif.get(), &ext) == GIF_ERROR)
                    refuse(path, "corrupt GIF extension (" + gif_error(gif->Error) + ")");
            continue;
        }
        if (type != IMAGE_DESC_RECORD_TYPE) continue;
        check_size(path, w, h, clip.frames.size() + 1);
        if (DGifGetImageDesc(gif.get()) == GIF_ERROR)
            refuse(path, "corrupt GIF frame (" + gif_error(gif->Error) + ")");
        const GifImageDesc& d = gif->Image;
        if (d.Left < 0 || d.Top < 0 || d.Width < 1 || d.Height < 1 || d.Width > w - d.Left || d.Height > h - d.Top)
            refuse(path, "frame " + std::to_string(clip.frames.size() + 1) + " lies outside the " +
                             std::to_string(w) + "x" + std::to_string(h) + " screen");
        const ColorMapObject* cmap = d.ColorMap ? d.ColorMap : gif->SColorMap;
        if (cmap == nullptr) refuse(path, "a frame has no colour table");
        const render::Image before = gcb.DisposalMode == DISPOSE_PREVIOUS ? canvas : render::Image();
        draw_gif_image(gif.get(), *cmap, gcb.TransparentColor, canvas, path);
        clip.frames.push_back(canvas);
        delay_cs += gcb.DelayTime > 0 ? gcb.DelayTime : 0;
        if (gcb.DisposalMode == DISPOSE_BACKGROUND) {
            for (int y = d.Top; y < d.Top + d.Height; ++y)
                std::fill_n(canvas.pixel(d.Left, y), size_t(d.Width) * 4, uint8_t{0});
        } else if (gcb.DisposalMode == DISPOSE_PREVIOUS) {
            canvas = before;
        }
        gcb = GraphicsControlBlock{DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
    }
    if (clip.frames.empty()) refuse(path, "the GIF has no frames");
    if (delay_cs > 0) clip.fps = 100.0 * double(clip.frames.size()) / double(delay_cs);
    return clip;
}

Clip read_frame_folder(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (lower_extension(it->path()) != ".png" || !it->is_regular_file(ec)) continue;
        files.push_back(it->path());
        if (files.size() > size_t(kMaxFrames)) refuse(folder, "more than " + std::to_string(kMaxFrames) + " frames");
    }
    if (ec) refuse(folder, "cannot list the folder (" + ec.message() + ")");
    if (files.empty()) refuse(folder, "no .png frames in the folder");
    std::sort(files.begin(), files.end());
    Clip clip;
    for (const auto& file : files) {
        std::string error;
        auto image = render::read_image(file, &error, size_t(kMaxSide) * kMaxSide);
        if (!image) throw ClipError(error);
        if (clip.frames.empty()) check_size(file, image->width, image->height, files.size());
        else if (image->width != clip.width() || image->height != clip.height())
            refuse(file, std::to_string(image->width) + "x" + std::to_string(image->height) +
                             ", the first frame is " + std::to_string(clip.width()) + "x" +
                             std::to_string(clip.height()));
        clip.frames.push_back(std::move(*image));
    }
    return clip;
}

Clip read_flipbook(const std::filesystem::path& sheet) {
    std::filesystem::path sidecar = sheet;
    sidecar.replace_extension(".json");
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(sidecar, ec);
    if (ec) refuse(sheet, "a flipbook sheet needs its sidecar " + sidecar.string() + " (" + ec.message() + ")");
    if (bytes > kMaxSidecarBytes) refuse(sidecar, "more than " + std::to_string(kMaxSidecarBytes) + " bytes");
    std::ifstream in(sidecar, std::ios::binary);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) refuse(sidecar, "not a flipbook sidecar (not a JSON object)");
    auto field = [&](const char* group, const char* key) {
        const nlohmann::json* v = group ? (j.contains(group) && j[group].is_object() && j[group].contains(key)
                                               ? &j[group][key] : nullptr)
                                        : (j.contains(key) ? &j[key] : nullptr);
        const std::string name = group ? std::string(group) + "." + key : std::string(key);
        if (v == nullptr || !v->is_number_integer()) refuse(sidecar, name + ": missing or not an integer");
        const auto n = v->get<int64_t>();
        if (n < 1 || n > kMaxSide) refuse(sidecar, name + ": " + std::to_string(n) + " is not in 1.." + std::to_string(kMaxSide));
        return int(n);
    };
    const int columns = field("grid", "columns"), rows = field("grid", "rows");
    const int cw = field("cell", "width"), ch = field("cell", "height");
    const int frames = field(nullptr, "frames");
    if (int64_t(frames) > int64_t(columns) * rows)
        refuse(sidecar, "frames: " + std::to_string(frames) + " do not fit a " + std::to_string(columns) + "x" +
                            std::to_string(rows) + " grid");
    check_size(sidecar, cw, ch, size_t(frames));
    std::string error;
    auto image = render::read_image(sheet, &error, kMaxPixels);
    if (!image) throw ClipError(error);
    if (int64_t(image->width) != int64_t(columns) * cw || int64_t(image->height) != int64_t(rows) * ch)
        refuse(sheet, std::to_string(image->width) + "x" + std::to_string(image->height) + " does not match its sidecar (" +
                          std::to_string(columns) + "x" + std::to_string(rows) + " cells of " + std::to_string(cw) +
                          "x" + std::to_string(ch) + ")");
    Clip clip;
    if (j.contains("fps") && j["fps"].is_number() && j["fps"].get<double>() > 0) clip.fps = j["fps"].get<double>();
    for (int k = 0; k < frames; ++k) {
        render::Image cell(cw, ch);
        const int x0 = (k % columns) * cw, y0 = (k / columns) * ch;
        for (int y = 0; y < ch; ++y) std::copy_n(image->pixel(x0, y0 + y), size_t(cw) * 4, cell.pixel(0, y));
        clip.frames.push_back(std::move(cell));
    }
    return clip;
}

}  // namespace neatfx::clip
