// The load run of `neatfx bench serve` (load.h) and its readers' event loops (load_readers.h): a
// short run against the real server is clean; readers against a server that closes after a few
// answers go on, and against one that answers wrongly (not JSON, other bytes, an error status,
// no Content-Length, nobody listening) count it.
#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "server/load.h"
#include "server/load_readers.h"

namespace neatfx::server {
namespace {

using Clock = std::chrono::steady_clock;

TEST(Load, AShortRunHasNoErrorsAndReadsEveryPublishBack) {
    LoadOptions o;
    o.readers = 20;
    o.publishers = 2;
    o.seconds = 1.5;
    o.reader_loops = 2;
    o.slow_publish_ms = 0.0;  // every publish of the run counts as slow: the count is theirs, seeds left out
    const LoadReport r = run_load(o);
    EXPECT_EQ(r.errors, 0) << (r.error_samples.empty() ? "" : r.error_samples[0]);
    EXPECT_EQ(r.slow_publishes, r.published - o.publishers);
    EXPECT_EQ(r.slow_publishes, r.publish.count);
    EXPECT_EQ(r.mismatched_reads, 0);
    EXPECT_GT(r.list.count, 20);
    EXPECT_GT(r.file.count, 20);
    EXPECT_GT(r.published, o.publishers);  // the seed effects and some published during the run
    EXPECT_EQ(r.stored, r.published);
    EXPECT_EQ(r.identical, r.published);
}

/// A server on a free loopback port whose answers the test chooses.
class FakeGallery : public ::testing::Test {
protected:
    void SetUp() override {
        port_ = http_.bind_to_any_port("127.0.0.1");
        ASSERT_GT(port_, 0);
    }
    void TearDown() override {
        http_.stop();
        if (serving_.joinable()) serving_.join();
    }
    ReaderResults read_for(double seconds, int readers = 4) {
        if (!serving_.joinable()) serving_ = std::thread([this] { http_.listen_after_bind(); });
        while (!http_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
        const auto pick = [](Rng&) { return std::make_shared<const PublishedEffect::element_type>("abc", "the published bytes"); };
        return run_readers(port_, readers, 2, deadline, 1, pick);
    }
    httplib::Server http_;
    std::thread serving_;
    int port_ = 0;
};

// httplib's server closes a keep-alive connection after 5 requests by default ("Connection:
// close"): the readers connect anew.
TEST_F(FakeGallery, RightAnswersAreCountedAndPassed) {
    http_.Get("/api/effects", [](const httplib::Request&, httplib::Response& res) { res.set_content("[{\"id\": \"abc\"}]", "application/json"); });
    http_.Get("/api/effects/abc", [](const httplib::Request&, httplib::Response& res) { res.set_content("the published bytes", "application/json"); });
    const ReaderResults r = read_for(0.3);
    EXPECT_EQ(r.errors, 0) << (r.samples.empty() ? "" : r.samples[0]);
    EXPECT_EQ(r.mismatched, 0);
    EXPECT_GT(r.list_ms.size(), 8u);
    EXPECT_GT(r.file_ms.size(), 8u);
}

TEST_F(FakeGallery, AListThatIsNoJsonArrayAndAFileWithOtherBytesAreCaught) {
    http_.Get("/api/effects", [](const httplib::Request&, httplib::Response& res) { res.set_content("[{\"id\": \"abc\"", "application/json"); });
    http_.Get("/api/effects/abc", [](const httplib::Request&, httplib::Response& res) { res.set_content("the published byteZ", "application/json"); });
    const ReaderResults r = read_for(0.3);
    ASSERT_GT(r.list_ms.size(), 0u);
    EXPECT_EQ(r.errors, static_cast<int64_t>(r.list_ms.size()));
    EXPECT_EQ(r.mismatched, static_cast<int64_t>(r.file_ms.size()));
    ASSERT_FALSE(r.samples.empty());
    EXPECT_NE(r.samples[0].find("list: not a JSON array"), std::string::npos) << r.samples[0];
}

TEST_F(FakeGallery, AnErrorStatusAndAnAnswerWithoutLengthAreErrors) {
    http_.Get("/api/effects", [](const httplib::Request&, httplib::Response& res) {
        res.status = 503;
        res.set_content("[]", "application/json");
    });
    http_.Get("/api/effects/abc", [](const httplib::Request&, httplib::Response& res) {
        res.set_chunked_content_provider("application/json", [](size_t, httplib::DataSink& sink) {
            sink.write("the published bytes", 19);
            sink.done();
            return true;
        });
    });
    const ReaderResults r = read_for(0.3);
    ASSERT_GT(r.list_ms.size(), 0u);
    ASSERT_GT(r.file_ms.size(), 0u);
    EXPECT_EQ(r.errors, static_cast<int64_t>(r.list_ms.size() + r.file_ms.size()));
    bool saw_status = false, saw_length = false;
    for (const auto& s : r.samples) {
        saw_status |= s.find("list: answer HTTP/1.1 503") != std::string::npos;
        saw_length |= s.find("file: an answer without Content-Length") != std::string::npos;
    }
    EXPECT_TRUE(saw_status && saw_length) << r.samples.size() << " samples, the first: " << r.samples[0];
}

TEST(LoadReaders, NobodyListeningIsAnErrorPerReaderAndEndsAtOnce) {
    // A port that was free a moment ago, bound and closed without listening.
    const int probe = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof a;
    ASSERT_EQ(bind(probe, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ASSERT_EQ(getsockname(probe, reinterpret_cast<sockaddr*>(&a), &size), 0);
    close(probe);
    const int port = ntohs(a.sin_port);
    const auto started = Clock::now();
    const ReaderResults r = run_readers(port, 6, 2, Clock::now() + std::chrono::seconds(30), 1,
                                        [](Rng&) { return std::make_shared<const PublishedEffect::element_type>("abc", "x"); });
    EXPECT_LT(Clock::now() - started, std::chrono::seconds(5));
    EXPECT_EQ(r.errors, 6);
    ASSERT_FALSE(r.samples.empty());
    EXPECT_NE(r.samples[0].find("connect"), std::string::npos) << r.samples[0];
}

}  // namespace
}  // namespace neatfx::server
