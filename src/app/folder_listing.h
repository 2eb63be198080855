// What the file browser lists: the folders and .neatfx effect files of one folder, filtered by a
// part of the name, folders first, each group sorted by name, hidden entries left out, and never
// more than kMaxListed (a huge folder is cut, and says so). Pure: the file system only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace neatfx::app {

inline constexpr size_t kMaxListed = 2000;

struct FolderEntry {
    std::string name;  ///< the file or folder name, no path
    bool folder = false;
    std::uintmax_t bytes = 0;  ///< a file's size
};

struct FolderListing {
    std::filesystem::path folder;
    std::vector<FolderEntry> entries;
    std::string error;       ///< why the folder could not be read ("" when it could)
    bool truncated = false;  ///< more than kMaxListed matched
};

/// The folders and .neatfx files in `folder` whose names contain `filter`, ignoring case.
FolderListing list_folder(const std::filesystem::path& folder, std::string_view filter);

}  // namespace neatfx::app
