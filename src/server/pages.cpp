// The gallery's web pages (pages.h). Ids reach the store only after gallery::valid_gallery_id;
// an asset is looked up by name in web::asset's fixed set, never as a path.
#include "server/pages.h"

#include <httplib.h>

#include <string_view>
#include <vector>

#include "io/effect_file.h"
#include "io/readable_text.h"
#include "web/assets.h"
#include "web/html.h"
#include "web/pages.h"

namespace neatfx::server {

namespace {

constexpr const char* kHtml = "text/html; charset=utf-8";

/// A small page saying what went wrong, with the status.
void page_error(httplib::Response& res, int status, const std::string& message) {
    res.status = status;
    res.set_content("<!doctype html>\n<meta charset=\"utf-8\">\n<title>neatfx gallery</title>\n<p>" +
                        web::escape_html(io::readable_text(message)) + "</p>\n<p><a href=\"/\">The gallery</a></p>\n",
                    kHtml);
}

/// A query parameter as a whole number 0..999999999, `fallback` when absent; -1 if malformed.
int64_t number(const httplib::Request& req, const char* name, int64_t fallback) {
    if (!req.has_param(name)) return fallback;
    const std::string text = req.get_param_value(name);
    if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoll(text);
}

}  // namespace

void Pages::gallery(const httplib::Request& req, httplib::Response& res) {
    web::GalleryQuery query;
    query.sort = req.has_param("sort") ? req.get_param_value("sort") : "new";
    if (query.sort != "new" && query.sort != "top") return page_error(res, 400, "sort must be new or top");
    const int64_t offset = number(req, "offset", 0), limit = number(req, "limit", query.limit);
    if (offset < 0 || limit < 1 || limit > 100) return page_error(res, 400, "offset is a whole number and limit 1..100");
    query.offset = offset;
    query.limit = static_cast<int>(limit);
    gallery::ListQuery list;
    list.sort = query.sort == "top" ? gallery::Sort::Top : gallery::Sort::New;
    list.limit = static_cast<size_t>(limit) + 1;  // one more: is there a next page?
    list.offset = offset;
    const std::string key = "page/" + query.sort + "/" + std::to_string(limit) + "/" + std::to_string(offset);
    try {
        const SharedText page = lists_.answer(key, [this, list, query, limit] {
            std::vector<gallery::EffectRecord> items = store_.list(list);
            const bool more = items.size() > static_cast<size_t>(limit);
            if (more) items.pop_back();
            return web::gallery_page(items, query, more);
        });
        res.set_content(*page, kHtml);
    } catch (const gallery::StoreError& e) {
        page_error(res, e.kind == gallery::ErrorKind::BadInput ? 400 : 500, e.what());
    } catch (const web::PageError& e) {  // a stored record the pages refuse
        page_error(res, 500, e.what());
    }
}

void Pages::effect(const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    if (!gallery::valid_gallery_id(id)) return page_error(res, 404, "no such effect");
    const auto record = store_.record(id);
    const auto file = store_.file(id);
    const auto ancestors = store_.lineage(id);
    const auto children = store_.children(id);
    if (!record || !file || !ancestors || !children) return page_error(res, 404, "no such effect");
    try {
        res.set_content(web::effect_page(*record, *ancestors, *children, preview(id, *file)), kHtml);
    } catch (const std::exception& e) {  // web::PageError, or a stored file the loader refuses
        page_error(res, 500, e.what());
    }
}

void Pages::asset(const httplib::Request& req, httplib::Response& res) {
    const auto a = web::asset(std::string_view(req.matches[1].first, req.matches[1].second));
    if (!a) return page_error(res, 404, "no such file");
    res.set_content(std::string(a->bytes), std::string(a->content_type));
}

web::Preview Pages::preview(const std::string& id, const std::string& file) {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (const auto it = previews_.find(id); it != previews_.end()) return it->second;
    }
    web::Preview made = web::make_preview(io::effect_from_text(file).effect);  // outside the lock: 0.1 s
    const std::lock_guard<std::mutex> lock(mutex_);
    if (previews_.emplace(id, made).second) {
        made_.emplace(serial_++, id);
        while (previews_.size() > kMaxCachedPreviews) {
            previews_.erase(made_.begin()->second);
            made_.erase(made_.begin());
        }
    }
    return made;
}

}  // namespace neatfx::server
