// Atomic writes: temporary file in the target's folder, write, fsync, rename (io/atomic_write.h).
#include "io/atomic_write.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace neatfx::io {

namespace {

std::string error_text(const std::filesystem::path& path, const char* what, int err) {
    return path.string() + ": " + what + " (" + std::strerror(err) + ")";
}

}  // namespace

std::string write_file_atomic(const std::filesystem::path& path, std::string_view data) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return path.string() + ": cannot save: the path is a folder";
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
    std::string tmp_name = ".";  // (built in steps: GCC 12 warns falsely on "." + string)
    tmp_name += path.filename().string();
    tmp_name += ".tmp-XXXXXX";
    std::string tmpl = (dir / tmp_name).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) return error_text(path, "cannot create a temporary file next to it", errno);
    const auto abandon = [&](const char* what) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmpl.c_str());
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
    if (::fchmod(fd, 0644) != 0) return abandon("cannot set permissions");
    if (::fsync(fd) != 0) return abandon("fsync failed");
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmpl.c_str());
        return error_text(path, "close failed", err);
    }
    if (::rename(tmpl.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmpl.c_str());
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
