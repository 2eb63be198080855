// What the gallery knows of one published effect besides its file: a row of the list, of a
// lineage and of the children, and what the web pages (web/) show. The store (gallery/) fills it;
// the file itself is kept byte for byte beside it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace neatfx::gallery {

inline constexpr size_t kMaxTitleBytes = 200;  ///< bytes of UTF-8 in a title

struct EffectRecord {
    std::string id;                    ///< the gallery's id: 16 lower-case hex digits, made by the store
    std::string title;                 ///< the publisher's title, raw UTF-8 (pages must escape it)
    std::string author;                ///< the publishing user's name
    std::string effect_class;          ///< "generic", "beam", "plane" or "trail"
    std::vector<std::string> parents;  ///< gallery ids it was branched from, in the order given
    int64_t created = 0;               ///< seconds since 1970-01-01 UTC
    double rating = 0;                 ///< mean rating, 1..5; 0 while unrated
    int64_t ratings = 0;               ///< how many users rated it

    friend bool operator==(const EffectRecord&, const EffectRecord&) = default;
};

}  // namespace neatfx::gallery
