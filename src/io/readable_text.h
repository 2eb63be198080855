// Text that is safe to show and to store as JSON: a message that quotes bytes from an untrusted
// file (a parser's "last read: ..." of a PNG opened as an effect) or a path from the file system
// may hold bytes that are not UTF-8. readable_text keeps valid UTF-8 and writes every other byte,
// and every control byte but tab and newline, as \xNN.
#pragma once

#include <string>
#include <string_view>

namespace neatfx::io {

std::string readable_text(std::string_view text);

/// The length of the well-formed UTF-8 sequence (RFC 3629: no overlongs, no surrogates, at most
/// U+10FFFF) that starts at `text[at]`, or 0 if none does. Control bytes count as sequences.
size_t utf8_sequence_length(std::string_view text, size_t at);

}  // namespace neatfx::io
