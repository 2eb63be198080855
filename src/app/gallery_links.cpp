/// The nearest gallery ancestor (gallery_links.h).
#include "app/gallery_links.h"

#include <deque>
#include <unordered_set>

namespace neatfx::app {

std::string nearest_gallery_ancestor(const std::string& lineage_id, const LineageParents& parents,
                                     const GalleryIds& published) {
    if (lineage_id.empty() || published.empty()) return "";
    std::deque<std::string> queue{lineage_id};
    std::unordered_set<std::string> seen{lineage_id};
    while (!queue.empty()) {
        const std::string id = std::move(queue.front());
        queue.pop_front();
        if (const auto hit = published.find(id); hit != published.end()) return hit->second;
        const auto up = parents.find(id);
        if (up == parents.end()) continue;
        for (const std::string& p : up->second) {
            if (!p.empty() && seen.insert(p).second) queue.push_back(p);
        }
    }
    return "";
}

std::string server_address(const std::string& typed) {
    const size_t first = typed.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    size_t last = typed.find_last_not_of(" \t/");
    if (last == std::string::npos || last < first) return "";
    return typed.substr(first, last - first + 1);
}

}  // namespace neatfx::app
