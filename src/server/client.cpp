// The client calls (client.h) on httplib::Client.
#include "server/client.h"

#include <cctype>
#include <optional>
#include <string_view>
#include <utility>

#include <httplib.h>

#include <nlohmann/json.hpp>

#include "gallery/upload.h"
#include "server/json.h"

namespace neatfx::server {

namespace {

constexpr size_t kMaxHostChars = 253;  // a DNS name's limit

bool host_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
}

}  // namespace

void use_client_settings(httplib::Client& c) {
    c.set_connection_timeout(kClientTimeoutSeconds);
    c.set_read_timeout(kClientTimeoutSeconds);
    c.set_write_timeout(kClientTimeoutSeconds);
    c.set_tcp_nodelay(true);
}

namespace {

/// The client for `server`, else nullopt with `error` set to what is wrong with the address:
/// cpp-httplib throws on a scheme it lacks and on a port past int's range, so only an address
/// parse_server_address made reaches its constructor.
std::optional<httplib::Client> connect(const std::string& server, std::string& error) {
    const ServerAddress at = parse_server_address(server);
    if (at.url.empty()) {
        error = at.error;
        return std::nullopt;
    }
    std::optional<httplib::Client> c(std::in_place, at.url);
    use_client_settings(*c);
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

ServerAddress parse_server_address(std::string_view typed) {
    const auto bad = [&](const std::string& why) {
        return ServerAddress{"", "the server address \"" + std::string(typed.substr(0, 80)) + "\" " + why};
    };
    std::string_view rest = typed;
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    if (const size_t at = rest.find("://"); at != std::string_view::npos) {
        std::string scheme(rest.substr(0, at));
        for (char& c : scheme) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (scheme != "http") return bad("starts with " + scheme.substr(0, 16) + "://: a gallery server speaks http://");
        rest.remove_prefix(at + 3);
    }
    while (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
    if (rest.empty()) return bad("is empty: type http://host:port");
    std::string_view host = rest, port;
    if (rest.front() == '[') {  // [::1]:8080
        const size_t close = rest.find(']');
        if (close == std::string_view::npos) return bad("has a '[' with no ']'");
        host = rest.substr(0, close + 1);
        rest.remove_prefix(close + 1);
        if (!rest.empty() && rest.front() != ':') return bad("has something after its host's ']' that is not :port");
        if (!rest.empty()) port = rest.substr(1);
        if (host.size() < 3 || host.substr(1, host.size() - 2).find_first_not_of("0123456789:") != std::string_view::npos)
            return bad("has an IPv6 host that is not digits and colons");
    } else if (const size_t colon = rest.find(':'); colon != std::string_view::npos) {
        host = rest.substr(0, colon);
        port = rest.substr(colon + 1);
        if (port.empty()) return bad("has a ':' with no port after it");
    }
    if (!host.empty() && host.front() != '[') {
        for (char c : host) {
            if (c == '/') return bad("has a path: type only http://host:port");
            if (!host_char(c)) return bad("has a character a host name cannot hold");
        }
    }
    if (host.empty()) return bad("has no host");
    if (host.size() > kMaxHostChars) return bad("has a host name longer than " + std::to_string(kMaxHostChars) + " characters");
    if (!port.empty()) {
        if (port.find('/') != std::string_view::npos) return bad("has a path: type only http://host:port");
        const bool digits = port.size() <= 5 && port.find_first_not_of("0123456789") == std::string_view::npos;
        const int n = digits ? std::stoi(std::string(port)) : 0;
        if (n < 1 || n > 65535) return bad("has a port that is not a number from 1 to 65535");
    }
    return {"http://" + std::string(host) + (port.empty() ? "" : ":" + std::string(port)), ""};
}

PublishAnswer publish(const std::string& server, const std::string& token, const std::string& title,
                      const std::vector<std::string>& parents, const std::string& file) {
    httplib::Params params{{"title", title}};
    for (const auto& p : parents) params.emplace("parent", p);
    PublishAnswer out;
    auto c = connect(server, out.error);
    if (!c) return out;
    const httplib::Headers headers{{"Authorization", "Bearer " + token}};
    const auto r = c->Post(httplib::append_query_params("/api/effects", params), headers, file, "application/json");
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
    ListAnswer out;
    auto c = connect(server, out.error);
    if (!c) return out;
    const auto r = c->Get(httplib::append_query_params("/api/effects", params));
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
    auto c = connect(server, out.error);
    if (!c) return out;
    // No file bigger than an upload may be is read: the download stops there.
    const auto r = c->Get("/api/effects/" + id, [](uint64_t done, uint64_t) { return done <= gallery::kMaxUploadBytes; });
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
