// A reference clip read into memory: an animated GIF (giflib, composed frame by frame), a folder
// of PNG frames (sorted by name) or a flipbook sheet with its JSON sidecar (as `neatfx flipbook`
// writes it). Every size is checked against the limits below before anything is decoded, so a
// bad file gets a ClipError naming the problem, never an unbounded allocation.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "render/image.h"

namespace neatfx::clip {

inline constexpr int kMaxFrames = 1000;              ///< frames a clip may have
inline constexpr int kMaxSide = 4096;                ///< pixels, a frame's width or height
inline constexpr size_t kMaxPixels = 32u << 20;      ///< all frames' pixels together (128 MiB RGBA)
inline constexpr size_t kMaxSidecarBytes = 1u << 16; ///< a flipbook's JSON sidecar

/// What cannot be read, naming the file and the problem.
class ClipError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Clip {
    std::vector<render::Image> frames;  ///< at least one, all the same size, straight alpha
    double fps = 0.0;                   ///< frames per second the file gives (0: it gives none)
    int width() const { return frames.empty() ? 0 : frames[0].width; }
    int height() const { return frames.empty() ? 0 : frames[0].height; }
};

/// True when `path` names a clip rather than an effect: a folder, a .gif or a .png.
bool is_clip_path(const std::filesystem::path& path);

/// Reads the clip `path` names: a folder of .png frames, a .gif, or a .png flipbook sheet (its
/// sidecar is the same path ending in .json). Throws ClipError.
Clip read_clip(const std::filesystem::path& path);

Clip read_gif(const std::filesystem::path& path);
Clip read_frame_folder(const std::filesystem::path& folder);
Clip read_flipbook(const std::filesystem::path& sheet);

}  // namespace neatfx::clip
