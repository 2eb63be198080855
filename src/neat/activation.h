// The activation functions a genome can name (the paper's Table I, gaussian, abs, identity and
// NEAT's steepened sigmoid); the maths lives in net/activation.h, so neat/ never depends on net/.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace neatfx::neat {

enum class Activation : uint8_t {
    BipolarSigmoid,  ///< 2/(1+e^{-4.9x}) - 1, in (-1, 1)
    Tanh,            ///< tanh(x), in (-1, 1)
    Sine,            ///< sin(x)
    Cosine,          ///< cos(x)
    Tangent,         ///< tan(x), input clamped so the output stays bounded
    Ramp,            ///< x clamped to [-1, 1]
    Step,            ///< -1 for x < 0, +1 otherwise
    Gaussian,        ///< 2e^{-x^2} - 1, in (-1, 1]
    Abs,             ///< |x|, bounded
    Identity,        ///< x, bounded
    Sigmoid,         ///< 1/(1+e^{-4.9x}), in (0, 1): NEAT's XOR function
};

inline constexpr int kActivationCount = 11;

/// Stable lower-case name used in files and the UI ("tanh", "bipolar_sigmoid", ...).
std::string_view activation_name(Activation a);

/// Inverse of activation_name; nullopt for an unknown name.
std::optional<Activation> activation_from_name(std::string_view name);

/// The paper's Table I set, which random particle-effect genomes draw from.
inline constexpr std::array<Activation, 7> kPaperActivations = {
    Activation::BipolarSigmoid, Activation::Tanh, Activation::Sine, Activation::Cosine,
    Activation::Tangent,        Activation::Ramp, Activation::Step};

}  // namespace neatfx::neat
