// The gallery's web pages beside the API (server.cpp registers them): `/` (the list, newest or
// top, paged), `/effects/ID` (the live preview, lineage and children) and `/assets/NAME`, made by
// web/ from the store. The gallery's pages are kept with the API's list answers (ListCache, remade
// by each write); each effect's preview data is made once and kept (the file never changes).
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>

#include "gallery/repository.h"
#include "server/read_cache.h"
#include "web/preview.h"

namespace httplib {
struct Request;
struct Response;
}  // namespace httplib

namespace neatfx::server {

/// Previews kept at most (about 10-100 KB each); the oldest made goes first.
inline constexpr size_t kMaxCachedPreviews = 256;

class Pages {
public:
    /// `lists` keeps the gallery's pages; the server's writes remake them (ListCache::written).
    Pages(gallery::Repository& store, ListCache& lists) : store_(store), lists_(lists) {}

    void gallery(const httplib::Request& req, httplib::Response& res);  ///< GET /
    void effect(const httplib::Request& req, httplib::Response& res);   ///< GET /effects/ID (matches[1])
    void asset(const httplib::Request& req, httplib::Response& res);    ///< GET /assets/NAME (matches[1])

private:
    /// The preview of effect `id`, whose published file is `file`: made on first use, then kept.
    web::Preview preview(const std::string& id, const std::string& file);

    gallery::Repository& store_;
    ListCache& lists_;
    std::mutex mutex_;
    std::map<std::string, web::Preview> previews_;
    std::map<size_t, std::string> made_;  ///< order made -> id, for dropping the oldest
    size_t serial_ = 0;
};

}  // namespace neatfx::server
