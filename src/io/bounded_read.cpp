#include "io/bounded_read.h"

#include <algorithm>
#include <fstream>
#include <system_error>

namespace neatfx::io {

std::string read_file_bounded(const std::filesystem::path& path, size_t max_bytes,
                              std::string_view kind, std::string& out) {
    const std::string name = path.string();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return name + ": cannot open (no such file)";
    if (!std::filesystem::is_regular_file(status)) return name + ": not a regular file";
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return name + ": cannot read its size (" + ec.message() + ")";
    if (size > max_bytes)
        return name + ": " + std::to_string(size) + " bytes is larger than the limit of " +
               std::to_string(max_bytes) + " bytes for " + std::string(kind);
    std::ifstream in(path, std::ios::binary);
    if (!in) return name + ": cannot open";
    // Read at most one byte past the limit, in case the file grew since it was measured.
    out.assign(static_cast<size_t>(size) + 1, '\0');
    in.read(out.data(), static_cast<std::streamsize>(out.size()));
    out.resize(static_cast<size_t>(in.gcount()));
    if (in.bad()) return name + ": read failed";
    return {};
}

size_t json_nesting_depth(std::string_view text, size_t limit) {
    size_t depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
            if (deepest > limit) return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

}  // namespace neatfx::io
