// HTML escaping and gallery ids (web/html.h).
#include "web/html.h"

namespace neatfx::web {

std::string escape_html(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

bool valid_id(std::string_view id) {
    if (id.size() != 16) return false;
    for (const char c : id)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    return true;
}

const std::string& checked_id(const std::string& id, std::string_view what) {
    if (!valid_id(id))
        throw PageError(std::string(what) + ": \"" + escape_html(id.substr(0, 40)) +
                        "\" is not a gallery id (16 lower-case hex digits)");
    return id;
}

}  // namespace neatfx::web
