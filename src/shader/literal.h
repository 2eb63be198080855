// Numbers and names as they appear in generated source: locale-independent, shortest
// round-trip float literals that every back end's compiler reads, never NaN or infinity, and
// identifiers made only of [A-Za-z0-9_] (docs/architecture.md, "Generated shaders").
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace neatfx::shader {

/// A generator's refusal: the effect needs what the back end lacks, or a value cannot be written.
/// The message names the feature or the value ("godot: the beam class: ...").
struct GenerateError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// `x` as a float literal that reads back as exactly x in float: "0.5", "1.0", "-2.5e-07",
/// "3.0e+08" (always a '.' before any exponent, no suffix, no locale). Throws GenerateError
/// naming `what` for NaN or infinity.
std::string literal(float x, std::string_view what);

/// `x` as an unsigned literal in the form every back end accepts: "uint(12345)".
std::string uint_literal(uint32_t x);

/// `name` with every character outside [A-Za-z0-9_] replaced by '_', prefixed by '_' when it
/// starts with a digit or is empty: "Dc" -> "Dc", "2x" -> "_2x", "a-b" -> "a_b".
std::string identifier(std::string_view name);

}  // namespace neatfx::shader
