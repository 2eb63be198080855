// The gallery's client side, for `neatfx publish` and the editor's Publish and Browse: HTTP
// calls to a gallery server (cpp-httplib's client) that answer with what the server said or
// why it could not be reached. Never throws for a network or server failure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gallery/record.h"
#include "gallery/repository.h"

namespace httplib {
class Client;
}

namespace neatfx::server {

/// A gallery server's address as a person types or pastes it: "http://host:port", "host:port"
/// (http assumed) or either with a trailing '/'. `url` is "http://host:port" for the calls below;
/// when empty, `error` names what is wrong (a scheme other than http, no host, a path, a port
/// outside 1-65535).
struct ServerAddress {
    std::string url;
    std::string error;
};
ServerAddress parse_server_address(std::string_view typed);

/// How long neatfx's own calls wait to connect, to send, and for each part of an answer.
inline constexpr int kClientTimeoutSeconds = 30;

/// Gives `c` the settings of neatfx's own calls: the waits above, and TCP_NODELAY (httplib
/// writes headers and body apart, and Nagle's algorithm would hold the body back).
void use_client_settings(httplib::Client& c);

struct PublishAnswer {
    int status = 0;      ///< the HTTP status; 0 when the server could not be reached
    std::string id;      ///< 201: the new effect's id
    std::string url;     ///< 201: its page, relative to the server ("/effects/ID")
    std::string error;   ///< otherwise: the server's message or the connection failure
    bool ok() const { return status == 201; }
};

/// POST /api/effects?title=T&parent=... with `file` as the body and the Bearer token.
/// `server`: as parse_server_address takes it; a malformed one is an error answer (status 0).
PublishAnswer publish(const std::string& server, const std::string& token, const std::string& title,
                      const std::vector<std::string>& parents, const std::string& file);

struct ListAnswer {
    int status = 0;
    std::vector<gallery::EffectRecord> effects;
    std::string error;
    bool ok() const { return status == 200; }
};

/// GET /api/effects?sort=new|top&limit=N&offset=K.
ListAnswer list(const std::string& server, gallery::Sort sort, size_t limit, int64_t offset);

struct FileAnswer {
    int status = 0;
    std::string bytes;  ///< 200: the file as published
    std::string error;
    bool ok() const { return status == 200; }
};

/// GET /api/effects/ID: the file, to open as a seed; the download stops (an error) past
/// gallery::kMaxUploadBytes.
FileAnswer fetch_file(const std::string& server, const std::string& id);

}  // namespace neatfx::server
