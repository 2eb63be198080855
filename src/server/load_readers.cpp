// The load's readers (load_readers.h): loopback sockets on an epoll set per loop, read without
// blocking, each connection sending its next GET as soon as the last answer is read and checked. The server is
// ours (httplib), so an answer is a status line, headers with Content-Length, and the body.
#include "server/load_readers.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>

namespace neatfx::server {

namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kTimeout = std::chrono::seconds(5);  // as httplib's client waits for an answer

struct Reader {
    int fd = -1;
    Rng rng;
    int64_t requests = 0;
    PublishedEffect pick;  ///< the file asked for; null for a list
    Clock::time_point started;
    bool waiting = false;  ///< a request is out and its answer not yet whole
    std::string in;        ///< the answer so far
};

/// The value of header `name` (lower case) in a header block, or nullopt.
std::optional<std::string_view> header(std::string_view head, std::string_view name) {
    for (size_t at = head.find("\r\n"); at != std::string_view::npos; at = head.find("\r\n", at + 2)) {
        const std::string_view line = head.substr(at + 2, head.find("\r\n", at + 2) - (at + 2));
        if (line.size() <= name.size() || line[name.size()] != ':') continue;
        bool same = true;
        for (size_t k = 0; k < name.size() && same; ++k) same = std::tolower(static_cast<unsigned char>(line[k])) == name[k];
        if (!same) continue;
        std::string_view value = line.substr(name.size() + 1);
        while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
        return value;
    }
    return std::nullopt;
}

/// Content-Length of a header block, or -1 if it has none (or not a number below 2^40).
int64_t content_length(std::string_view head) {
    const auto value = header(head, "content-length");
    if (!value || value->empty() || value->size() > 12) return -1;
    int64_t n = 0;
    for (const char c : *value) {
        if (c < '0' || c > '9') return -1;
        n = n * 10 + (c - '0');
    }
    return n;
}

class Readers {
public:
    Readers(int port, int count, uint64_t seed, const std::function<PublishedEffect(Rng&)>& pick)
        : pick_(pick), readers_(static_cast<size_t>(count)) {
        address_.sin_family = AF_INET;
        address_.sin_port = htons(static_cast<uint16_t>(port));
        address_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        epoll_ = epoll_create1(EPOLL_CLOEXEC);
        if (epoll_ < 0) throw std::runtime_error(std::string("bench serve: epoll: ") + std::strerror(errno));
        for (size_t r = 0; r < readers_.size(); ++r) readers_[r].rng = Rng(seed * 7919 + r);
    }
    ~Readers() {
        for (Reader& reader : readers_) disconnect(reader);
        close(epoll_);
    }
    Readers(const Readers&) = delete;
    Readers& operator=(const Readers&) = delete;

    ReaderResults run(Clock::time_point deadline) {
        for (Reader& reader : readers_) send_next(reader);
        epoll_event events[256];
        auto next_sweep = Clock::now() + std::chrono::milliseconds(100);
        while (busy()) {
            const int n = epoll_wait(epoll_, events, 256, 100);
            for (int i = 0; i < n; ++i) {
                Reader& reader = readers_[events[i].data.u64];
                if (reader.waiting && receive(reader)) finish(reader, deadline);
            }
            if (Clock::now() >= next_sweep) {  // answers that never come
                next_sweep = Clock::now() + std::chrono::milliseconds(100);
                for (Reader& reader : readers_) {
                    if (reader.waiting && Clock::now() - reader.started > kTimeout) fail(reader, deadline, "no answer in 5 s");
                }
            }
        }
        return std::move(results_);
    }

private:
    bool busy() const {
        for (const Reader& reader : readers_) {
            if (reader.waiting) return true;
        }
        return false;
    }

    void disconnect(Reader& reader) {
        if (reader.fd >= 0) close(reader.fd);  // closing takes it out of the epoll set
        reader.fd = -1;
    }

    /// A blocking connect (loopback answers at once), then non-blocking for the requests.
    bool connect_reader(Reader& reader, size_t index) {
        reader.fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        if (reader.fd < 0) return false;
        const int one = 1;
        setsockopt(reader.fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        timeval limit{5, 0};
        setsockopt(reader.fd, SOL_SOCKET, SO_SNDTIMEO, &limit, sizeof limit);
        epoll_event ev{};
        ev.events = EPOLLIN;
        ev.data.u64 = index;
        if (connect(reader.fd, reinterpret_cast<const sockaddr*>(&address_), sizeof address_) != 0 ||
            epoll_ctl(epoll_, EPOLL_CTL_ADD, reader.fd, &ev) != 0) {
            disconnect(reader);
            return false;
        }
        return true;
    }

    void send_next(Reader& reader) {
        const size_t index = static_cast<size_t>(&reader - readers_.data());
        reader.pick = reader.requests++ % 2 == 0 ? nullptr : pick_(reader.rng);
        const std::string request = "GET " +
                                    (reader.pick ? "/api/effects/" + reader.pick->first : std::string("/api/effects?sort=new&limit=20")) +
                                    " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
        reader.in.clear();
        reader.started = Clock::now();
        reader.waiting = true;
        if (reader.fd < 0 && !connect_reader(reader, index)) return fail(reader, {}, std::string("connect: ") + std::strerror(errno));
        // A request is far under the socket's buffer: one blocking send (SO_SNDTIMEO bounds it).
        if (::send(reader.fd, request.data(), request.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(request.size())) {
            fail(reader, {}, std::string("send: ") + std::strerror(errno));
        }
    }

    /// Reads what has come; true once the answer is whole (or broken: then `in` says so).
    bool receive(Reader& reader) {
        char buffer[65536];
        const ssize_t got = recv(reader.fd, buffer, sizeof buffer, MSG_DONTWAIT);
        if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return false;
        if (got <= 0) {
            broken_ = got == 0 ? "the server closed the connection" : std::string("recv: ") + std::strerror(errno);
            return true;
        }
        reader.in.append(buffer, static_cast<size_t>(got));
        const size_t head_end = reader.in.find("\r\n\r\n");
        if (head_end == std::string::npos) return false;
        const int64_t length = content_length(std::string_view(reader.in).substr(0, head_end + 2));
        if (length < 0) {
            broken_ = "an answer without Content-Length";
            return true;
        }
        return reader.in.size() >= head_end + 4 + static_cast<size_t>(length);
    }

    void finish(Reader& reader, Clock::time_point deadline) {
        if (!broken_.empty()) {
            const std::string why = std::move(broken_);
            broken_.clear();
            return fail(reader, deadline, why);
        }
        const double ms = record(reader);
        const size_t head_end = reader.in.find("\r\n\r\n");
        const std::string_view body = std::string_view(reader.in).substr(head_end + 4);
        if (!reader.in.starts_with("HTTP/1.1 200 ")) {
            error(reader, "answer " + reader.in.substr(0, std::min<size_t>(head_end, reader.in.find("\r\n"))), ms);
        } else if (reader.pick) {
            if (body != reader.pick->second) ++results_.mismatched;
        } else if (body != valid_list_) {  // the same bytes as the last list that parsed are as good
            if (body.empty() || body.front() != '[' || !nlohmann::json::accept(body)) {
                error(reader, "not a JSON array", ms);
            } else {
                valid_list_ = body;
            }
        }
        const auto connection = header(std::string_view(reader.in).substr(0, head_end + 2), "connection");
        if (connection && *connection == "close") disconnect(reader);  // the next request connects anew
        next(reader, deadline);
    }

    /// The reader's next request, or, past the deadline, its connection closed (an idle
    /// connection the server then closes must not keep waking the loop).
    void next(Reader& reader, Clock::time_point deadline) {
        reader.waiting = false;
        if (Clock::now() < deadline) return send_next(reader);
        disconnect(reader);
    }

    void fail(Reader& reader, Clock::time_point deadline, const std::string& why) {
        error(reader, why, record(reader));
        disconnect(reader);
        next(reader, deadline);
    }

    double record(const Reader& reader) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - reader.started).count();
        (reader.pick ? results_.file_ms : results_.list_ms).push_back(ms);
        return ms;
    }

    void error(const Reader& reader, const std::string& what, double ms) {
        ++results_.errors;
        if (results_.samples.size() >= 5) return;
        char took[32];
        std::snprintf(took, sizeof took, " after %.1f ms", ms);
        results_.samples.push_back(std::string(reader.pick ? "file: " : "list: ") + what + took);
    }

    std::function<PublishedEffect(Rng&)> pick_;
    std::vector<Reader> readers_;
    sockaddr_in address_{};
    int epoll_ = -1;
    std::string broken_;  ///< why the answer receive() just ended is broken
    std::string valid_list_;  ///< the last list answer that parsed as a JSON array (lists change only on writes)
    ReaderResults results_;
};

}  // namespace

ReaderResults run_readers(int port, int readers, int loops, Clock::time_point deadline, uint64_t seed,
                          const std::function<PublishedEffect(Rng&)>& pick) {
    loops = std::clamp(loops, 1, std::max(1, readers));
    if (readers <= 0) return {};
    // Each loop's readers and generators are made before any starts, so a bad start throws here.
    std::vector<std::unique_ptr<Readers>> parts;
    for (int l = 0; l < loops; ++l) {
        const int share = readers / loops + (l < readers % loops ? 1 : 0);
        parts.push_back(std::make_unique<Readers>(port, share, seed + static_cast<uint64_t>(l) * 104729, pick));
    }
    std::vector<ReaderResults> results(parts.size());
    std::vector<std::thread> threads;
    for (size_t l = 1; l < parts.size(); ++l) threads.emplace_back([&, l] { results[l] = parts[l]->run(deadline); });
    results[0] = parts[0]->run(deadline);
    for (auto& t : threads) t.join();
    ReaderResults all = std::move(results[0]);
    for (size_t l = 1; l < results.size(); ++l) {
        const ReaderResults& r = results[l];
        all.list_ms.insert(all.list_ms.end(), r.list_ms.begin(), r.list_ms.end());
        all.file_ms.insert(all.file_ms.end(), r.file_ms.begin(), r.file_ms.end());
        all.errors += r.errors;
        all.mismatched += r.mismatched;
        for (const auto& sample : r.samples) {
            if (all.samples.size() < 5) all.samples.push_back(sample);
        }
    }
    return all;
}

}  // namespace neatfx::server
