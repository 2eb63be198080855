// Literals and identifiers for generated source (shader/literal.h).
#include "shader/literal.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace neatfx::shader {

std::string literal(float x, std::string_view what) {
    if (!std::isfinite(x)) throw GenerateError(std::string(what) + ": not a finite number");
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest, "C" always
    if (ec != std::errc()) throw GenerateError(std::string(what) + ": cannot be written");
    std::string s(buf, end);
    const size_t e = s.find_first_of("eE");
    const std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e);
    std::string out = mantissa.find('.') == std::string::npos ? mantissa + ".0" : mantissa;
    if (!exponent.empty()) out += "e" + exponent.substr(1);
    return out;
}

std::string uint_literal(uint32_t x) {
    char buf[16];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    return "uint(" + std::string(buf, ec == std::errc() ? end : buf) + ")";
}

std::string identifier(std::string_view name) {
    std::string out;
    for (const char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        out += ok ? c : '_';
    }
    if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out.insert(out.begin(), '_');
    return out;
}

}  // namespace neatfx::shader
