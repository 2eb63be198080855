// Which gallery effect a candidate branches from: the editor remembers the gallery id of each
// effect it opened from the gallery or published (by lineage id), and "Branch of" is the nearest
// of those among the candidate's ancestors, found by walking the lineage parents the session's
// generations hold. Pure: no ImGui, no network.
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace neatfx::app {

/// Lineage id -> the ids of its lineage parents, as the session's candidates say.
using LineageParents = std::unordered_map<std::string, std::vector<std::string>>;
/// Lineage id -> the gallery id of that effect (opened from the gallery or published; the session
/// keeps them, iec::SessionState::gallery_ids).
using GalleryIds = std::map<std::string, std::string>;

/// The gallery id of the nearest effect among `lineage_id` itself and its ancestors (breadth
/// first: parents before grandparents, a crossover's first parent before its second) that
/// `published` knows; "" when none does. Each id is visited once, so a malformed lineage with a
/// cycle ends.
std::string nearest_gallery_ancestor(const std::string& lineage_id, const LineageParents& parents,
                                     const GalleryIds& published);

/// A typed server address as the client takes it: spaces around it and trailing '/' dropped
/// ("http://127.0.0.1:8080/ " -> "http://127.0.0.1:8080"), so "SERVER/effects/ID" reads right.
std::string server_address(const std::string& typed);

}  // namespace neatfx::app
