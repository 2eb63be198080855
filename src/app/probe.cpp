// The test probe's registry and its JSON (probe.h).
#include "app/probe.h"

#include <cctype>

namespace neatfx::app {

namespace {

bool all_digits(std::string_view s) {
    if (s.empty() || s.size() > 6) return false;
    for (char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

}  // namespace

void Probe::begin_frame() {
    entries_.clear();
    rects_.clear();
}

void Probe::rect(std::string_view id, Rect r) {
    rects_[std::string(id)] = r;
    entries_[std::string(id)] = nlohmann::json::array({r.x, r.y, r.w, r.h});
}

void Probe::value(std::string_view id, nlohmann::json v) { entries_[std::string(id)] = std::move(v); }

const Rect* Probe::find(std::string_view id) const {
    const auto it = rects_.find(id);
    return it == rects_.end() ? nullptr : &it->second;
}

nlohmann::json Probe::json() const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [id, v] : entries_) {
        nlohmann::json* at = &out;
        size_t start = 0;
        for (;;) {
            const size_t slash = id.find('/', start);
            const std::string_view part = std::string_view(id).substr(start, slash == std::string::npos ? id.npos : slash - start);
            if (all_digits(part) && (at->is_null() || at->is_array())) {
                at = &(*at)[static_cast<size_t>(std::stoul(std::string(part)))];
            } else if (at->is_null() || at->is_object()) {
                at = &(*at)[std::string(part)];
            } else {
                at = nullptr;  // ids that clash ("a/1" and "a/b"): the later one is left out
                break;
            }
            if (slash == std::string::npos) break;
            start = slash + 1;
        }
        if (at != nullptr) *at = v;
    }
    return out;
}

}  // namespace neatfx::app
