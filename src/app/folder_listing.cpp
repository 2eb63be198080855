/// Reading and filtering a folder for the file browser (folder_listing.h).
#include "app/folder_listing.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace neatfx::app {
namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

FolderListing list_folder(const std::filesystem::path& folder, std::string_view filter) {
    FolderListing out;
    out.folder = folder;
    const std::string want = lower(filter);
    std::error_code ec;
    std::filesystem::directory_iterator it(folder, std::filesystem::directory_options::skip_permission_denied, ec);
    if (ec) {
        out.error = folder.string() + ": " + ec.message();
        return out;
    }
    for (const std::filesystem::directory_iterator end; it != end; it.increment(ec)) {
        if (ec) break;
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (!want.empty() && lower(name).find(want) == std::string::npos) continue;
        std::error_code kind;
        FolderEntry e;
        e.name = name;
        e.folder = it->is_directory(kind);
        if (!e.folder) {
            if (it->path().extension() != ".neatfx" || !it->is_regular_file(kind)) continue;
            e.bytes = it->file_size(kind);
        }
        if (out.entries.size() == kMaxListed) {
            out.truncated = true;
            break;
        }
        out.entries.push_back(std::move(e));
    }
    if (ec && out.entries.empty()) out.error = folder.string() + ": " + ec.message();
    std::sort(out.entries.begin(), out.entries.end(), [](const FolderEntry& a, const FolderEntry& b) {
        if (a.folder != b.folder) return a.folder;
        return lower(a.name) < lower(b.name);
    });
    return out;
}

}  // namespace neatfx::app
