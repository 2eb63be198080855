// Animated GIF encoding (giflib 5): one median-cut palette for the whole animation and an ordered
// dither that does not shimmer from frame to frame; loops forever, delays spread to match the fps.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "render/image.h"

namespace neatfx::render {

/// Highest fps a GIF plays reliably (browsers slow delays under 2 centiseconds down).
inline constexpr double kMaxGifFps = 50.0;

/// The palette (r, g, b per entry, at most `colours` entries, 2..256) that median cut finds
/// for these frames' opaque colours (alpha is ignored).
std::vector<uint8_t> median_cut_palette(std::span<const Image> frames, int colours = 256);

/// The GIF file's bytes for `frames` (all the same size, at least one) as a looping animation
/// at `fps` (0 < fps <= kMaxGifFps), encoded in memory. `progress(done, total)` is called after
/// each frame is encoded (total = frames.size()). Between frames `cancel` is checked: a stop
/// request ends the encoding with nullopt and *error = "cancelled". nullopt with *error (when
/// not null) on bad frames or fps too.
std::optional<std::string> encode_gif(std::span<const Image> frames, double fps,
                                      std::string* error,
                                      const std::function<void(int, int)>& progress = {},
                                      std::stop_token cancel = {});

/// encode_gif, then one io::write_file_atomic (the old file stays intact on failure; the mode
/// is 0666 less the umask). Returns "" or a message naming the path.
std::string write_gif(const std::filesystem::path& path, std::span<const Image> frames,
                      double fps, const std::function<void(int, int)>& progress = {});

}  // namespace neatfx::render
