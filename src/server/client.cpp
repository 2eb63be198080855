// The client calls (client.h) on httplib::Client.
#include "server/client.h"

#include <httplib.h>

#include <nlohmann/json.hpp>

#include "gallery/upload.h"
#include "server/json.h"

namespace neatfx::server {

namespace {

constexpr int kTimeoutSeconds = 30;

httplib::Client connect(const std::string& server) {
    httplib::Client c(server);
    c.set_connection_timeout(kTimeoutSeconds);
    c.set_read_timeout(kTimeoutSeconds);
    c.set_write_timeout(kTimeoutSeconds);
    c.set_tcp_nodelay(true);
    return c;
}

/// The "error" of a JSON answer, else the status line's words.
std::string error_of(const httplib::Result& r) {
    if (!r) return "cannot reach the server: " + httplib::to_string(r.error());
    const auto j = nlohmann::json::parse(r->body, nullptr, false);
    if (j.is_object() && j.contains("error") && j["error"].is_string()) return j["error"].get<std::string>();
    return "HTTP " + std::to_string(r->status);
}

}  // namespace

PublishAnswer publish(const std::string& server, const std::string& token, const std::string& title,
                      const std::vector<std::string>& parents, const std::string& file) {
    httplib::Params params{{"title", title}};
    for (const auto& p : parents) params.emplace("parent", p);
    auto c = connect(server);
    const httplib::Headers headers{{"Authorization", "Bearer " + token}};
    const auto r = c.Post(httplib::append_query_params("/api/effects", params), headers, file, "application/json");
    PublishAnswer out;
    out.status = r ? r->status : 0;
    if (out.status == 201) {
        const auto j = nlohmann::json::parse(r->body, nullptr, false);
        if (j.is_object() && j.value("id", "") != "") {
            out.id = j["id"].get<std::string>();
            out.url = j.value("url", "");
            return out;
        }
        out.error = "the server's answer has no id";
        return out;
    }
    out.error = error_of(r);
    return out;
}

ListAnswer list(const std::string& server, gallery::Sort sort, size_t limit, int64_t offset) {
    const httplib::Params params{{"sort", sort == gallery::Sort::Top ? "top" : "new"},
                                 {"limit", std::to_string(limit)},
                                 {"offset", std::to_string(offset)}};
    auto c = connect(server);
    const auto r = c.Get(httplib::append_query_params("/api/effects", params));
    ListAnswer out;
    out.status = r ? r->status : 0;
    if (out.status != 200) {
        out.error = error_of(r);
        return out;
    }
    const auto j = nlohmann::json::parse(r->body, nullptr, false);
    if (!j.is_array()) {
        out.status = 0;
        out.error = "the server's list is not a JSON array";
        return out;
    }
    for (const auto& row : j) {
        auto record = record_from_json(row);
        if (!record) {
            out.status = 0;
            out.error = "the server's list holds a malformed record";
            return out;
        }
        out.effects.push_back(std::move(*record));
    }
    return out;
}

FileAnswer fetch_file(const std::string& server, const std::string& id) {
    FileAnswer out;
    if (!gallery::valid_gallery_id(id)) {
        out.error = "\"" + id.substr(0, 64) + "\" is not a gallery id (16 hex digits)";
        return out;
    }
    auto c = connect(server);
    // No file bigger than an upload may be is read: the download stops there.
    const auto r = c.Get("/api/effects/" + id, [](uint64_t done, uint64_t) { return done <= gallery::kMaxUploadBytes; });
    out.status = r ? r->status : 0;
    if (out.status == 200) {
        out.bytes = r->body;
    } else if (!r && r.error() == httplib::Error::Canceled) {
        out.error = "the file is larger than a published effect may be (" + std::to_string(gallery::kMaxUploadBytes) + " bytes)";
    } else {
        out.error = error_of(r);
    }
    return out;
}

}  // namespace neatfx::server
