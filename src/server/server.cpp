// The gallery server's HTTP side (server.h): the routes of the API and of the web pages
// (pages.h), token checks and rate limits, and the JSON answers. Every id from a URL or a query is checked with
// gallery::valid_gallery_id before it reaches the store or names a file.
#include "server/server.h"

#include <httplib.h>

#include <sys/socket.h>

#include <chrono>
#include <cmath>

#include "gallery/repository.h"
#include "gallery/upload.h"
#include "io/readable_text.h"
#include "server/json.h"
#include "server/pages.h"
#include "server/rate_limit.h"
#include "server/read_cache.h"

namespace neatfx::server {

namespace {

using httplib::Request;
using httplib::Response;
using nlohmann::json;

void answer(Response& res, int status, const json& j) {
    res.status = status;
    res.set_content(answer_text(j), "application/json");
}

void refuse(Response& res, int status, const std::string& message) {
    answer(res, status, {{"error", io::readable_text(message)}});
}

int status_for(gallery::ErrorKind kind) {
    switch (kind) {
        case gallery::ErrorKind::BadInput: return 400;
        case gallery::ErrorKind::NotFound: return 404;
        case gallery::ErrorKind::Storage: return 500;
    }
    return 500;
}

json records_json(const std::vector<gallery::EffectRecord>& records) {
    json out = json::array();
    for (const auto& r : records) out.push_back(record_to_json(r));
    return out;
}

/// A query parameter as a whole number 0..999999999, `fallback` when absent, nullopt if not.
std::optional<int64_t> number_param(const Request& req, const char* name, int64_t fallback) {
    if (!req.has_param(name)) return fallback;
    const std::string text = req.get_param_value(name);
    if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::stoll(text);
}

}  // namespace

struct GalleryServer::Impl {
    Impl(gallery::Repository& s, ServerOptions o)
        : store(s),
          options(std::move(o)),
          limiter(options.writes_per_second, options.write_burst, options.clock),
          previews(options.data / "previews", options.preview),
          files(options.file_cache_bytes),
          pages(s, lists) {
        if (!options.now) {
            options.now = [] {
                return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
            };
        }
        const size_t threads = static_cast<size_t>(std::max(1, options.threads));
        http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
        http.set_payload_max_length(gallery::kMaxUploadBytes);
        http.set_keep_alive_max_count(1000000);  // a connection keeps its thread anyway (see threads)
        http.set_tcp_nodelay(true);  // headers and body go out as separate writes: no 40 ms Nagle wait
        http.set_read_timeout(5);
        http.set_write_timeout(5);
        http.set_default_headers({{"X-Content-Type-Options", "nosniff"}, {"Cache-Control", "no-store"}});
        http.set_socket_options([this](socket_t sock) {
            httplib::default_socket_options(sock);
            listening = sock;  // the last one made is the one bound (bind tries each address in turn)
        });
        routes();
    }

    /// httplib's listen() asks for a backlog of 5 (CPPHTTPLIB_LISTEN_BACKLOG, compiled into
    /// Debian's library). A burst of connections beyond it overflows the accept queue: the kernel
    /// drops their handshakes and segments and answers with SYN cookies; a request sent in two
    /// segments (httplib's client writes headers and body apart) whose first was dropped fails
    /// the cookie check on its second and is reset, and others wait past the client's timeout.
    /// Listening again on the bound socket raises the backlog to the system's limit.
    bool widen_backlog() const { return listening >= 0 && ::listen(listening, SOMAXCONN) == 0; }

    /// The user of the request's Bearer token, after its rate limit; else answers 401 or 429.
    std::optional<std::string> writer(const Request& req, Response& res) {
        const std::string header = req.get_header_value("Authorization");
        const std::string token = header.starts_with("Bearer ") ? header.substr(7) : "";
        const auto user = token.empty() ? std::nullopt : store.user_for_token(token);
        if (!user) {
            res.set_header("WWW-Authenticate", "Bearer");
            refuse(res, 401, header.empty() ? "a publishing token is needed: Authorization: Bearer TOKEN"
                                            : "the publishing token is not valid");
            return std::nullopt;
        }
        if (const double wait = limiter.take(token); wait > 0) {
            const auto seconds = static_cast<int64_t>(std::ceil(wait));
            res.set_header("Retry-After", std::to_string(seconds));
            refuse(res, 429, "too many requests for this token; try again in " + std::to_string(seconds) + " s");
            return std::nullopt;
        }
        return user;
    }

    /// The body is read here rather than by httplib, whatever its declared type: httplib caps a
    /// body declared as a form (curl's default for --data-binary) at 8 KiB and merges its text
    /// into the query's parameters. The body cap (413 past it) still applies.
    void publish(const Request& req, Response& res, const httplib::ContentReader& read) {
        std::string body;
        if (req.is_multipart_form_data()) {
            read([](const httplib::MultipartFormData&) { return true; }, [](const char*, size_t) { return true; });
            return refuse(res, 415, "send the effect file itself as the body (curl --data-binary @FILE), not a form");
        }
        if (!read([&body](const char* data, size_t size) {
                body.append(data, size);
                return true;
            })) {
            return;  // httplib answers (413 past the cap, 400 for a broken body) through the error handler
        }
        const auto user = writer(req, res);
        if (!user) return;
        if (req.get_param_value_count("title") != 1) return refuse(res, 400, "give the title once: ?title=T");
        gallery::Upload upload;
        upload.body = std::move(body);
        const std::string title = req.get_param_value("title");
        upload.title = title;
        for (size_t i = 0; i < req.get_param_value_count("parent"); ++i) upload.parents.push_back(req.get_param_value("parent", i));
        upload.author = *user;
        upload.created = options.now();
        const gallery::UploadResult result = gallery::upload_effect(store, upload);
        // Before the answer. A refusal stored nothing; a storage failure may have committed.
        if (result.record || result.kind == gallery::ErrorKind::Storage) lists.written();
        if (result.too_large) return refuse(res, 413, result.error);
        if (!result.record) return refuse(res, status_for(result.kind), result.error);
        // The bytes stored are the body as it came: its first reads need not go to the store.
        files.put(result.record->id, std::make_shared<const std::string>(upload.body));
        res.set_header("Location", effect_url(result.record->id));
        answer(res, 201, {{"id", result.record->id}, {"url", effect_url(result.record->id)}});
    }

    void list(const Request& req, Response& res) {
        gallery::ListQuery query;
        const std::string sort = req.has_param("sort") ? req.get_param_value("sort") : "new";
        if (sort == "top") {
            query.sort = gallery::Sort::Top;
        } else if (sort != "new") {
            return refuse(res, 400, "sort must be new or top");
        }
        const auto limit = number_param(req, "limit", 20);
        const auto offset = number_param(req, "offset", 0);
        if (!limit || !offset) return refuse(res, 400, "limit and offset are whole numbers");
        query.limit = static_cast<size_t>(*limit);
        query.offset = *offset;
        const std::string key = sort + "/" + std::to_string(*limit) + "/" + std::to_string(*offset);
        try {
            const SharedText text = lists.answer(key, [this, query] { return answer_text(records_json(store.list(query))); });
            res.set_content(*text, "application/json");
        } catch (const gallery::StoreError& e) {
            refuse(res, status_for(e.kind), e.what());
        }
    }

    /// The published file of `id` from the cache, else from the store (then kept); null if unknown.
    SharedText published_file(const std::string& id) {
        if (SharedText kept = files.get(id)) return kept;
        auto bytes = store.file(id);  // a malformed id reads as unknown
        if (!bytes) return nullptr;
        auto shared = std::make_shared<const std::string>(std::move(*bytes));
        files.put(id, shared);
        return shared;
    }

    void file(const Request& req, Response& res) {
        const std::string id = req.matches[1];
        const SharedText bytes = published_file(id);
        if (!bytes) return refuse(res, 404, "no such effect");
        res.set_header("Content-Disposition", "attachment; filename=\"" + id + ".neatfx\"");
        res.set_content(*bytes, "application/json");
    }

    void lineage(const Request& req, Response& res, bool ancestors) {
        const std::string id = req.matches[1];
        const auto rows = ancestors ? store.lineage(id) : store.children(id);
        if (!rows) return refuse(res, 404, "no such effect");
        answer(res, 200, records_json(*rows));
    }

    void preview(const Request& req, Response& res) {
        const std::string id = req.matches[1];
        const SharedText bytes = published_file(id);
        if (!bytes) return refuse(res, 404, "no such effect");
        Preview p = previews.get(id, *bytes);
        if (p.status == Preview::Status::Busy) {
            res.set_header("Retry-After", "2");
            return refuse(res, 503, p.error);
        }
        if (p.status == Preview::Status::Failed) return refuse(res, 500, p.error);
        res.set_header("X-Preview", p.cached ? "cache" : "rendered");
        res.set_content(std::move(p.gif), "image/gif");
    }

    void rate(const Request& req, Response& res) {
        const auto user = writer(req, res);
        if (!user) return;
        const json body = json::parse(req.body, nullptr, false);
        if (!body.is_object() || !body.contains("stars") || !body["stars"].is_number_integer()) {
            return refuse(res, 400, "the body is {\"stars\": 1..5}");
        }
        try {
            const auto stars = body["stars"].get<int64_t>();
            const int clamped = stars < 0 || stars > 5 ? 0 : static_cast<int>(stars);
            const json rated = record_to_json(store.rate(req.matches[1], *user, clamped));
            lists.written();
            answer(res, 200, rated);
        } catch (const gallery::StoreError& e) {
            if (e.kind == gallery::ErrorKind::Storage) lists.written();  // it may have committed
            refuse(res, status_for(e.kind), e.what());
        }
    }

    void routes() {
        static const std::string kId = "([^/]+)";
        http.Post("/api/effects", [this](const Request& q, Response& r, const httplib::ContentReader& read) { publish(q, r, read); });
        http.Get("/api/effects", [this](const Request& q, Response& r) { list(q, r); });
        http.Get("/api/effects/" + kId, [this](const Request& q, Response& r) { file(q, r); });
        http.Get("/api/effects/" + kId + "/lineage", [this](const Request& q, Response& r) { lineage(q, r, true); });
        http.Get("/api/effects/" + kId + "/children", [this](const Request& q, Response& r) { lineage(q, r, false); });
        http.Get("/api/effects/" + kId + "/preview\\.gif", [this](const Request& q, Response& r) { preview(q, r); });
        http.Post("/api/effects/" + kId + "/rating", [this](const Request& q, Response& r) { rate(q, r); });
        http.Get("/", [this](const Request& q, Response& r) { pages.gallery(q, r); });
        http.Get("/effects/" + kId, [this](const Request& q, Response& r) { pages.effect(q, r); });
        http.Get("/assets/" + kId, [this](const Request& q, Response& r) { pages.asset(q, r); });
        // Answers httplib makes itself (404 for no route, 413 over the body cap) get a message too.
        http.set_error_handler(httplib::Server::HandlerWithResponse([](const Request&, Response& res) {
            if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
            const std::string message = res.status == 404   ? "no such resource"
                                        : res.status == 413 ? "the body is over " + std::to_string(gallery::kMaxUploadBytes) + " bytes"
                                                            : "the request was refused";
            refuse(res, res.status, message);
            return httplib::Server::HandlerResponse::Handled;
        }));
        http.set_exception_handler([](const Request&, Response& res, std::exception_ptr ep) {
            std::string message = "internal error";
            try {
                std::rethrow_exception(ep);
            } catch (const std::exception& e) {
                message += std::string(": ") + e.what();
            } catch (...) {
            }
            refuse(res, 500, message);
        });
    }

    gallery::Repository& store;
    ServerOptions options;
    RateLimiter limiter;
    Previews previews;
    FileCache files;
    ListCache lists;
    Pages pages;  ///< after lists, which it keeps its gallery pages in
    httplib::Server http;
    socket_t listening = -1;  ///< the listening socket, once bind() has made it
};

GalleryServer::GalleryServer(gallery::Repository& store, ServerOptions options)
    : impl_(std::make_unique<Impl>(store, std::move(options))) {}

GalleryServer::~GalleryServer() { stop(); }

int GalleryServer::bind(const std::string& host, int port) {
    const int bound = port == 0 ? impl_->http.bind_to_any_port(host) : impl_->http.bind_to_port(host, port) ? port : -1;
    return bound >= 0 && impl_->widen_backlog() ? bound : -1;
}

bool GalleryServer::run() { return impl_->http.listen_after_bind(); }

void GalleryServer::stop() { impl_->http.stop(); }

httplib::Server& GalleryServer::http() { return impl_->http; }

}  // namespace neatfx::server
