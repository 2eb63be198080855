#include "neat/activation.h"

namespace neatfx::neat {

namespace {
constexpr std::array<std::string_view, kActivationCount> kNames = {
    "bipolar_sigmoid", "tanh", "sine", "cosine", "tangent", "ramp",
    "step", "gaussian", "abs", "identity", "sigmoid"};
}

std::string_view activation_name(Activation a) {
    const auto i = static_cast<size_t>(a);
    return i < kNames.size() ? kNames[i] : std::string_view("unknown");
}

std::optional<Activation> activation_from_name(std::string_view name) {
    for (size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) return static_cast<Activation>(i);
    return std::nullopt;
}

}  // namespace neatfx::neat
