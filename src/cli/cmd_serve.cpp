// `neatfx serve`: the gallery server (server/) on a store (gallery/) until SIGTERM or SIGINT;
// `neatfx serve --add-user NAME` prints a new publishing token; `neatfx publish FILE` sends an
// effect to a server through the client calls the editor uses (server/client.h).
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "gallery/repository.h"
#include "gallery/upload.h"
#include "io/bounded_read.h"
#include "io/data_home.h"
#include "io/effect_file.h"
#include "server/client.h"
#include "server/server.h"

namespace neatfx::cli {

namespace {

struct ServeOptions {
    std::string db, host = "127.0.0.1", data, add_user;
    int port = 8080;
    server::ServerOptions server;
    int file_cache_mb = static_cast<int>(server.file_cache_bytes >> 20);
};

std::filesystem::path default_folder() {
    const auto home = io::data_home();
    return home.empty() ? std::filesystem::path("neatfx-gallery") : home / "neatfx";
}

int run_serve(ServeOptions& o) {
    std::error_code ec;
    if (o.db.empty()) {
        std::filesystem::create_directories(default_folder(), ec);
        o.db = "sqlite:" + (default_folder() / "gallery.sqlite").string();
    }
    std::unique_ptr<gallery::Repository> store;
    try {
        store = gallery::open_repository(o.db);
        if (!o.add_user.empty()) {
            const std::string token = store->add_user(o.add_user);
            std::printf("neatfx serve: a publishing token for %s (shown once; the server keeps only its hash):\n%s\n",
                        o.add_user.c_str(), token.c_str());
            return 0;
        }
    } catch (const gallery::StoreError& e) {
        std::fprintf(stderr, "neatfx serve: %s\n", e.what());
        return 1;
    }
    o.server.file_cache_bytes = static_cast<size_t>(o.file_cache_mb) << 20;
    o.server.data = o.data.empty() ? default_folder() / "gallery" : std::filesystem::path(o.data);
    // SIGTERM and SIGINT are blocked in every thread and taken by one that stops the server.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGTERM);
    sigaddset(&stop_signals, SIGINT);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    std::unique_ptr<server::GalleryServer> srv;
    try {
        srv = std::make_unique<server::GalleryServer>(*store, o.server);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neatfx serve: %s\n", e.what());
        return 1;
    }
    const int port = srv->bind(o.host, o.port);
    if (port < 0) {
        std::fprintf(stderr, "neatfx serve: cannot listen on %s:%d\n", o.host.c_str(), o.port);
        return 1;
    }
    std::atomic<bool> done{false};
    std::thread stopper([&] {
        const timespec tick{0, 200 * 1000 * 1000};
        while (!done) {
            if (sigtimedwait(&stop_signals, nullptr, &tick) > 0) {
                srv->stop();
                return;
            }
        }
    });
    std::printf("neatfx serve: listening on http://%s:%d (data %s)\n", o.host.c_str(), port, o.server.data.c_str());
    std::fflush(stdout);
    const bool served = srv->run();
    done = true;
    stopper.join();
    srv.reset();
    std::printf("neatfx serve: stopped\n");
    return served ? 0 : 1;
}

struct PublishOptions {
    std::string file, server, title, token_file;
    std::vector<std::string> parents;
};

int run_publish(const PublishOptions& o) {
    std::string token;
    if (!o.token_file.empty()) {
        if (const std::string bad = io::read_file_bounded(o.token_file, 4096, "a token file", token); !bad.empty()) {
            std::fprintf(stderr, "neatfx publish: %s\n", bad.c_str());
            return 1;
        }
        token = token.substr(0, token.find_first_of("\r\n"));
    } else if (const char* env = std::getenv("NEATFX_TOKEN"); env != nullptr) {
        token = env;
    }
    if (token.empty()) {
        std::fprintf(stderr, "neatfx publish: no token: give --token-file F or set NEATFX_TOKEN (neatfx serve --add-user NAME makes one)\n");
        return 2;
    }
    std::string bytes;
    if (const std::string bad = io::read_file_bounded(o.file, gallery::kMaxUploadBytes, "a published effect", bytes); !bad.empty()) {
        std::fprintf(stderr, "neatfx publish: %s\n", bad.c_str());
        return 1;
    }
    try {
        io::effect_from_text(bytes);  // the server's loader refuses it anyway; say so before sending
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx publish: %s: %s\n", o.file.c_str(), e.what());
        return 1;
    }
    const server::PublishAnswer a = server::publish(o.server, token, o.title, o.parents, bytes);
    if (!a.ok()) {
        std::fprintf(stderr, "neatfx publish: %s%s\n", a.status != 0 ? ("HTTP " + std::to_string(a.status) + ": ").c_str() : "",
                     a.error.c_str());
        return 1;
    }
    std::printf("published %s as %s: %s%s\n", o.file.c_str(), a.id.c_str(), o.server.c_str(), a.url.c_str());
    return 0;
}

}  // namespace

void register_serve(CLI::App& app) {
    auto o = std::make_shared<ServeOptions>();
    auto* cmd = app.add_subcommand("serve", "Run the gallery server (the HTTP API over SQLite or PostgreSQL)");
    cmd->add_option("--db", o->db, "sqlite:PATH or postgresql://... (default: sqlite in " + default_folder().string() + ")");
    cmd->add_option("--host", o->host, "Address to listen on")->capture_default_str();
    cmd->add_option("--port", o->port, "Port (0: any free one)")->capture_default_str()->check(CLI::Range(0, 65535));
    cmd->add_option("--data", o->data, "Folder of the preview cache (default: " + (default_folder() / "gallery").string() + ")");
    cmd->add_option("--add-user", o->add_user, "Make a publishing token for NAME, print it (last line) and exit");
    cmd->add_option("--threads", o->server.threads, "HTTP threads: clients served at once")->capture_default_str()->check(CLI::Range(1, 4096));
    cmd->add_option("--writes-per-second", o->server.writes_per_second, "Per token: publishes and ratings refilled per second")
        ->capture_default_str()->check(CLI::PositiveNumber);
    cmd->add_option("--write-burst", o->server.write_burst, "Per token: publishes and ratings at once")
        ->capture_default_str()->check(CLI::Range(1.0, 1e9));
    cmd->add_option("--render-workers", o->server.preview.workers, "Preview GIFs rendered at once")
        ->capture_default_str()->check(CLI::Range(1, 16));
    cmd->add_option("--file-cache-mb", o->file_cache_mb, "MiB of published files kept in memory (0: none)")
        ->capture_default_str()->check(CLI::Range(0, 65536));
    cmd->callback([o] { throw CLI::RuntimeError(run_serve(*o)); });
}

void register_publish(CLI::App& app) {
    auto o = std::make_shared<PublishOptions>();
    auto* cmd = app.add_subcommand("publish", "Publish an effect file to a gallery server");
    cmd->add_option("file", o->file, "Effect file (.neatfx)")->required();
    cmd->add_option("--server", o->server, "The server, http://HOST:PORT")->required();
    cmd->add_option("--title", o->title, "Title shown in the gallery")->required();
    cmd->add_option("--parent", o->parents, "Gallery id it was branched from (repeat for a crossover)");
    cmd->add_option("--token-file", o->token_file, "File holding the publishing token (default: $NEATFX_TOKEN)");
    cmd->callback([o] { throw CLI::RuntimeError(run_publish(*o)); });
}

}  // namespace neatfx::cli
