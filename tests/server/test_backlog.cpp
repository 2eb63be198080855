// The listen backlog: a burst of connections that arrives before the server accepts any (here the
// server is bound but not yet serving) is held by the kernel whole, and once serving, each of them
// gets its answer to a publish written in two segments (headers, then body, as httplib's client
// writes it). With httplib's own backlog of 5 the burst overflowed the accept queue.
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "gallery/repository.h"
#include "server/server.h"
#include "tests/server/server_fixture.h"

namespace neatfx::server {
namespace {

constexpr int kBurst = 64;  // far over httplib's backlog of 5, far under the system's

/// A non-blocking TCP socket whose connect to 127.0.0.1:`port` has started; -1 if it cannot start.
int start_connect(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return -1;
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 && errno != EINPROGRESS) {
        ::close(fd);
        return -1;
    }
    return fd;
}

/// How many of `fds` finished their handshake within `wait`.
int connected_within(const std::vector<int>& fds, std::chrono::milliseconds wait) {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    std::vector<bool> done(fds.size(), false);
    int count = 0;
    while (count < static_cast<int>(fds.size()) && std::chrono::steady_clock::now() < deadline) {
        std::vector<pollfd> pending;
        for (size_t i = 0; i < fds.size(); ++i) {
            if (!done[i]) pending.push_back({fds[i], POLLOUT, 0});
        }
        if (::poll(pending.data(), pending.size(), 50) <= 0) continue;
        for (const pollfd& p : pending) {
            int error = 1;
            socklen_t len = sizeof error;
            if (!(p.revents & POLLOUT) || ::getsockopt(p.fd, SOL_SOCKET, SO_ERROR, &error, &len) != 0 || error != 0) continue;
            for (size_t i = 0; i < fds.size(); ++i) {
                if (fds[i] == p.fd && !done[i]) {
                    done[i] = true;
                    ++count;
                }
            }
        }
    }
    return count;
}

bool send_all(int fd, const std::string& bytes) {
    for (size_t sent = 0; sent < bytes.size();) {
        const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) return false;
        sent += static_cast<size_t>(n);
    }
    return true;
}

/// POSTs `body` on `fd` in two writes and reads the answer to the end ("" if the connection failed).
std::string publish_in_two_segments(int fd, int port, const std::string& token, const std::string& body) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    const timeval timeout{30, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    const std::string headers = "POST /api/effects?title=burst HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                                "\r\nAuthorization: Bearer " + token + "\r\nContent-Type: application/json\r\nContent-Length: " +
                                std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n";
    if (!send_all(fd, headers) || !send_all(fd, body)) return "";
    std::string answer;
    char buf[4096];
    for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) answer.append(buf, static_cast<size_t>(n));
    return answer;
}

TEST(Backlog, ABurstOfConnectionsBeforeAcceptIsHeldAndEachPublishIsAnswered) {
    const auto dir = std::filesystem::temp_directory_path() / ("neatfx-backlog-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    {
        auto store = gallery::open_repository("sqlite:" + (dir / "gallery.sqlite").string(), 3);
        const std::string token = store->add_user("ada");
        ServerOptions o;
        o.data = dir / "data";
        o.threads = 8;
        o.write_burst = 1e9;  // the limiter is not what this tests
        GalleryServer server(*store, o);
        const int port = server.bind("127.0.0.1", 0);
        ASSERT_GT(port, 0);

        // Not serving yet: every handshake must complete in the kernel's queue. A connection
        // beyond the backlog has its SYN dropped and retried at 1, 3, 7 s, so it would not
        // complete in this wait while nothing accepts.
        std::vector<int> fds;
        for (int i = 0; i < kBurst; ++i) fds.push_back(start_connect(port));
        for (const int fd : fds) ASSERT_GE(fd, 0);
        EXPECT_EQ(connected_within(fds, std::chrono::milliseconds(5000)), kBurst);

        std::thread serving([&] { server.run(); });
        std::vector<std::string> answers(fds.size());
        std::vector<std::thread> clients;
        for (size_t i = 0; i < fds.size(); ++i) {
            const std::string body = testing::effect_file(100 + i);
            clients.emplace_back([&, i, body] { answers[i] = publish_in_two_segments(fds[i], port, token, body); });
        }
        for (auto& c : clients) c.join();
        int created = 0;
        for (const auto& a : answers) {
            EXPECT_TRUE(a.starts_with("HTTP/1.1 201")) << (a.empty() ? "(no answer: the connection was lost)" : a.substr(0, 200));
            created += a.starts_with("HTTP/1.1 201") ? 1 : 0;
        }
        EXPECT_EQ(created, kBurst);
        EXPECT_EQ(store->effect_count(), kBurst);
        for (const int fd : fds) ::close(fd);
        server.stop();
        serving.join();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace neatfx::server
