// Strict readers of single JSON values, shared by the file formats (genome JSON, the effect
// file, the session file). Each checks one value's type (and range) and throws
// Error("where: what"), `where` being the field's path ("genome.connections[3].weight"), so
// every format words the same mistake the same way. Error is the format's own exception type
// (io::GenomeJsonError, io::EffectFileError, iec::SessionFileError).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "io/readable_text.h"

namespace neatfx::io {

template <class Error>
[[noreturn]] void json_fail(const std::string& where, const std::string& what) {
    throw Error(readable_text(where + ": " + what));  // `what` may quote bytes of the file
}

/// true or false.
template <class Error>
bool json_bool(const nlohmann::json& j, const std::string& where) {
    if (!j.is_boolean()) json_fail<Error>(where, "expected true or false");
    return j.get<bool>();
}

/// A string of at most `max_bytes` bytes.
template <class Error>
std::string json_string(const nlohmann::json& j, const std::string& where, size_t max_bytes) {
    if (!j.is_string()) json_fail<Error>(where, "expected a string");
    const auto& s = j.get_ref<const std::string&>();
    if (s.size() > max_bytes) json_fail<Error>(where, "longer than " + std::to_string(max_bytes) + " bytes");
    return s;
}

/// A finite number (NaN and infinities are refused).
template <class Error>
double json_finite(const nlohmann::json& j, const std::string& where) {
    if (!j.is_number()) json_fail<Error>(where, "expected a number");
    const double d = j.get<double>();
    if (!std::isfinite(d)) json_fail<Error>(where, "not a finite number");
    return d;
}

}  // namespace neatfx::io
