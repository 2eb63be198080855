// server::fetch_file's cap: a file bigger than a publish may be (gallery::kMaxUploadBytes) is not
// read past the cap and comes back as an error, while one at the cap is read whole. The files
// come from a bare cpp-httplib server here, since the gallery server never stores such a file.
#include <atomic>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>

#include "gallery/upload.h"
#include "server/client.h"

namespace neatfx::server {
namespace {

TEST(ClientCap, AFileOverTheUploadCapIsRefusedAndOneAtItIsRead) {
    httplib::Server s;
    std::atomic<size_t> served{0};
    s.Get(R"(/api/effects/([0-9a-f]{16}))", [&](const httplib::Request& req, httplib::Response& res) {
        const size_t n = req.matches[1] == "000000000000000b" ? gallery::kMaxUploadBytes + 64 * 1024 : gallery::kMaxUploadBytes;
        res.set_content(std::string(n, 'x'), "application/json");
        served += n;
    });
    const int port = s.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port, 0);
    std::thread t([&] { s.listen_after_bind(); });
    const std::string url = "http://127.0.0.1:" + std::to_string(port);

    const FileAnswer big = fetch_file(url, "000000000000000b");
    EXPECT_FALSE(big.ok());
    EXPECT_TRUE(big.bytes.empty());
    EXPECT_NE(big.error.find("larger than a published effect may be"), std::string::npos) << big.error;

    const FileAnswer at_cap = fetch_file(url, "000000000000000a");
    EXPECT_TRUE(at_cap.ok()) << at_cap.error;
    EXPECT_EQ(at_cap.bytes.size(), gallery::kMaxUploadBytes);
    s.stop();
    t.join();
    EXPECT_GT(served.load(), gallery::kMaxUploadBytes);  // both were asked for
}

}  // namespace
}  // namespace neatfx::server
