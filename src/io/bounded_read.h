// Reading untrusted files without unbounded work: a whole-file read that checks the size before
// allocating, and a nesting-depth scan run before a JSON parser sees the text. Shared by the
// effect file (io/effect_file) and the session file (iec/session_file).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace neatfx::io {

/// Reads the regular file `path` into `out` if it holds at most `max_bytes` (usually 16 MiB for
/// effects). Returns "" on success, else a message naming the file ("PATH: ... larger than the
/// limit of N bytes for KIND"); nothing larger than max_bytes + 1 is ever allocated.
std::string read_file_bounded(const std::filesystem::path& path, size_t max_bytes,
                              std::string_view kind, std::string& out);

/// The deepest nesting of [ and { in JSON `text` (outside strings); stops counting past `limit`.
size_t json_nesting_depth(std::string_view text, size_t limit);

}  // namespace neatfx::io
