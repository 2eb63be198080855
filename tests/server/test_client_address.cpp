// server::parse_server_address: what a person types or pastes as a gallery server becomes the
// client's http://host:port, and anything cpp-httplib would throw on or misread is an error that
// names the problem; the calls answer such an address with that error (never an exception).
#include <string>

#include <gtest/gtest.h>

#include "server/client.h"

namespace neatfx::server {
namespace {

std::string url_of(const std::string& typed) { return parse_server_address(typed).url; }
std::string error_of(const std::string& typed) { return parse_server_address(typed).error; }

TEST(ClientAddress, TypedAndPastedFormsBecomeHttpHostPort) {
    EXPECT_EQ(url_of("http://127.0.0.1:8080"), "http://127.0.0.1:8080");
    EXPECT_EQ(url_of("127.0.0.1:8080"), "http://127.0.0.1:8080");
    EXPECT_EQ(url_of("  http://gallery.example:80/ "), "http://gallery.example:80");  // pasted from a browser
    EXPECT_EQ(url_of("HTTP://localhost"), "http://localhost");
    EXPECT_EQ(url_of("http://[::1]:9000"), "http://[::1]:9000");
    EXPECT_EQ(url_of("my-gallery_2.lan:65535"), "http://my-gallery_2.lan:65535");
}

TEST(ClientAddress, MalformedOnesNameTheProblem) {
    const auto says = [](const std::string& typed, const std::string& what) {
        const ServerAddress a = parse_server_address(typed);
        EXPECT_TRUE(a.url.empty()) << typed;
        EXPECT_NE(a.error.find(what), std::string::npos) << typed << ": " << a.error;
    };
    says("http://127.0.0.1:3609100000000000", "port that is not a number from 1 to 65535");  // crashed the editor
    says("http://127.0.0.1:0", "port");
    says("http://127.0.0.1:65536", "port");
    says("http://127.0.0.1:80a", "port");
    says("http://127.0.0.1:", "no port");
    says("ftp://host:21", "a gallery server speaks http://");  // cpp-httplib throws on a scheme it lacks
    says("https://host", "a gallery server speaks http://");
    says("", "is empty");
    says("   / ", "is empty");
    says("http://", "is empty");
    says("http://:8080", "no host");
    says("http://host:8080/effects/0123456789abcdef", "has a path");
    says("http://host/effects", "has a path");
    says("http://ho st:80", "character a host name cannot hold");
    says("http://[::1", "no ']'");
    says("http://[::1]x", "not :port");
    says("http://[fe80::zz]:1", "IPv6");
    says("http://" + std::string(300, 'a'), "longer than 253");
}

TEST(ClientAddress, TheCallsAnswerAMalformedAddressWithItsError) {
    const std::string bad = "http://127.0.0.1:99999999999";
    const PublishAnswer p = publish(bad, "token", "title", {}, "{}");
    EXPECT_EQ(p.status, 0);
    EXPECT_EQ(p.error, error_of(bad));
    const ListAnswer l = list("ftp://x", gallery::Sort::New, 24, 0);
    EXPECT_FALSE(l.ok());
    EXPECT_EQ(l.error, error_of("ftp://x"));
    const FileAnswer f = fetch_file("x:y", "0123456789abcdef");
    EXPECT_FALSE(f.ok());
    EXPECT_EQ(f.error, error_of("x:y"));
}

}  // namespace
}  // namespace neatfx::server
