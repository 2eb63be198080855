// Atomic writes: temporary file in the target's folder, write, fsync, rename (io/atomic_write.h).
#include "io/atomic_write.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace neatfx::io {

namespace {

std::string error_text(const std::filesystem::path& path, const char* what, int err) {
    return path.string() + ": " + what + " (" + std::strerror(err) + ")";
}

/// Creates a new file "DIR/.NAME.tmp-XXXXXXXX" (O_EXCL, `mode` less the umask: the mode any
/// new file gets; mkstemp would give 0600) and returns its descriptor, or -1 with errno set.
int create_temporary(const std::filesystem::path& dir, const std::filesystem::path& name, unsigned mode,
                     std::string& tmp_path) {
    static std::atomic<uint64_t> counter{0};
    static constexpr char kDigits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    for (int attempt = 0; attempt < 100; ++attempt) {
        // Unique within the process (the counter) and, with the pid and the clock, across them.
        uint64_t x = (uint64_t(::getpid()) << 40) ^ counter.fetch_add(1) ^
                     uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()) * 0x9E3779B97F4A7C15ull;
        std::string tmp_name = ".";  // (built in steps: GCC 12 warns falsely on "." + string)
        tmp_name += name.string();
        tmp_name += ".tmp-";
        for (int i = 0; i < 8; ++i, x /= 36) tmp_name += kDigits[x % 36];
        tmp_path = (dir / tmp_name).string();
        const int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, static_cast<mode_t>(mode & 0777));
        if (fd >= 0 || errno != EEXIST) return fd;
    }
    errno = EEXIST;
    return -1;
}

}  // namespace

std::string write_file_atomic(const std::filesystem::path& path, std::string_view data, unsigned mode) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return path.string() + ": cannot save: the path is a folder";
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
    std::string tmp;
    const int fd = create_temporary(dir, path.filename(), mode, tmp);
    if (fd < 0) return error_text(path, "cannot create a temporary file next to it", errno);
    const auto abandon = [&](const char* what) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        return error_text(path, what, err);
    };
    size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return abandon("write failed");
        }
        done += static_cast<size_t>(n);
    }
    if (::fsync(fd) != 0) return abandon("fsync failed");
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        return error_text(path, "close failed", err);
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        return error_text(path, "rename failed", err);
    }
    // Make the rename itself durable; a failure here does not undo the save.
    if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY); dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return {};
}

}  // namespace neatfx::io
