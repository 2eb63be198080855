// io::readable_text: what a message quoting untrusted bytes becomes before it is shown or stored.
#include "io/readable_text.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace neatfx::io {
namespace {

TEST(ReadableText, KeepsValidUtf8AsItIs) {
    const std::string text = "plain, caf\xC3\xA9, \xE2\x80\x94 dash, \xF0\x9F\x94\xA5 fire\ttab\nline";
    EXPECT_EQ(readable_text(text), text);
}

TEST(ReadableText, EscapesBytesThatAreNotUtf8) {
    EXPECT_EQ(readable_text("\x89PNG"), "\\x89PNG");                    // a PNG's first byte
    EXPECT_EQ(readable_text("a\xE2\x80"), "a\\xE2\\x80");               // cut short at the end
    EXPECT_EQ(readable_text("\xC0\xAF"), "\\xC0\\xAF");                 // an overlong '/'
    EXPECT_EQ(readable_text("\xED\xA0\x80"), "\\xED\\xA0\\x80");        // a surrogate
    EXPECT_EQ(readable_text("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
}

TEST(ReadableText, EscapesControlBytesButTabAndNewline) {
    EXPECT_EQ(readable_text(std::string("a\0b\r\x1B", 5)), "a\\x00b\\x0D\\x1B");
}

TEST(ReadableText, AnyBytesGiveTextThatJsonCanStore) {
    std::string all;
    for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
    const std::string text = readable_text(all + all.substr(128) + "\xE2\x89");
    EXPECT_NO_THROW((void)nlohmann::json(text).dump());  // dump() throws on invalid UTF-8
}

}  // namespace
}  // namespace neatfx::io
