// Atomic file writes shared by every saver in io/: the data goes to a temporary file in the same
// folder, is flushed and fsync'ed, then renamed over the target, so a reader sees the old file or
// the new one, never a half-written one, and a failed write leaves the old file intact.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace neatfx::io {

/// Writes `data` (bytes) to `path` atomically (POSIX: write, fsync, rename, fsync the folder).
/// The file gets the mode any newly created file gets: `mode` (0666 unless given; 0600 for a
/// file that holds a secret) less the process umask (0644 under the usual umask 022, 0600
/// under 077), or what the folder's default ACL says. The kernel applies it when the temporary
/// file is created (open with O_EXCL and `mode`), so there is no umask to read, no race with
/// threads that change it, and no moment when a secret's file is readable by others. The old
/// file's mode is not kept.
/// Returns "" on success, else "PATH: what failed (strerror)"; the temporary file is removed.
std::string write_file_atomic(const std::filesystem::path& path, std::string_view data, unsigned mode = 0666);

}  // namespace neatfx::io
