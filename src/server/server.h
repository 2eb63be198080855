// The gallery server (`neatfx serve`): the HTTP API of docs/architecture.md ("The gallery
// server") on cpp-httplib over a gallery::Repository. Uploads go through gallery::upload_effect;
// writes need a Bearer token and are rate-limited per token; preview GIFs come from Previews.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "server/previews.h"

namespace httplib {
class Server;
}

namespace neatfx::gallery {
class Repository;
}

namespace neatfx::server {

struct ServerOptions {
    std::filesystem::path data;  ///< folder of the server's files (previews/ for the GIF cache)
    /// HTTP worker threads. Each keep-alive connection holds one while it lasts, so this bounds
    /// the clients served at once (the others wait their turn).
    int threads = 64;
    double writes_per_second = 1.0;  ///< per token: publishes and ratings, refilled at this rate
    double write_burst = 30.0;       ///< per token: how many may come at once
    std::function<double()> clock;   ///< seconds for the rate limits (default: steady clock)
    std::function<int64_t()> now;    ///< seconds since 1970 for `created` (default: system clock)
    PreviewOptions preview;
    /// Bytes of published files kept in memory for GET /api/effects/ID (they never change).
    size_t file_cache_bytes = size_t{64} << 20;
};

class GalleryServer {
public:
    /// `store` must outlive the server. Throws std::filesystem::filesystem_error when the data
    /// folder cannot be made.
    GalleryServer(gallery::Repository& store, ServerOptions options);
    ~GalleryServer();
    GalleryServer(const GalleryServer&) = delete;
    GalleryServer& operator=(const GalleryServer&) = delete;

    /// Binds `host`:`port` (0: any free port) and listens with the system's largest backlog
    /// (SOMAXCONN), so a burst of connections waits for accept. Returns the port, or -1 if it
    /// cannot bind.
    int bind(const std::string& host, int port);
    /// Serves until stop(); false if it could not (not bound).
    bool run();
    /// Stops serving (from any thread; run() returns).
    void stop();

    /// The HTTP server, for routes served beside the API (the web pages).
    httplib::Server& http();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace neatfx::server
