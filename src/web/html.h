// The HTML rules every gallery page keeps: one escaping function for any stored text (titles,
// authors, messages) put into HTML text or a quoted attribute, and the check of a gallery id
// before it goes into a link, so no stored string ever becomes markup.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace neatfx::web {

/// `text` safe in HTML text and in a double- or single-quoted attribute value: & < > " ' become
/// entities; every other byte (UTF-8 included) is kept.
std::string escape_html(std::string_view text);

/// A gallery id as the store makes them (gallery/record.h): exactly 16 lower-case hex digits.
bool valid_id(std::string_view id);

/// Thrown by the page functions for a record whose id is not valid_id (a store bug or hostile
/// data): the page is refused rather than linking to an arbitrary path.
struct PageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// The id, checked: throws PageError naming `what` ("lineage") when !valid_id(id).
const std::string& checked_id(const std::string& id, std::string_view what);

}  // namespace neatfx::web
