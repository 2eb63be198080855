// Atomic file writes shared by every saver in io/: the data goes to a temporary file in the same
// folder, is flushed and fsync'ed, then renamed over the target, so a reader sees the old file or
// the new one, never a half-written one, and a failed write leaves the old file intact.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace neatfx::io {

/// Writes `data` (bytes) to `path` atomically (POSIX: write, fsync, rename, fsync the folder).
/// Returns "" on success, else "PATH: what failed (strerror)"; the temporary file is removed.
std::string write_file_atomic(const std::filesystem::path& path, std::string_view data);

}  // namespace neatfx::io
