// Helpers for the effect-file tests: evolved sample effects of every class and error capture.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/effect_file.h"
#include "tests/evo/sample_assets.h"

namespace neatfx::io::testing {

using evo::testing::sample_effect;

/// The EffectFileError message effect_from_text throws for `text`, or "" if it loads.
inline std::string text_error(std::string_view text) {
    try {
        (void)effect_from_text(text);
    } catch (const EffectFileError& e) {
        return e.what();
    }
    return "";
}

/// The same for a JSON object.
inline std::string json_error(const nlohmann::json& j) {
    try {
        (void)effect_from_json(j);
    } catch (const EffectFileError& e) {
        return e.what();
    }
    return "";
}

}  // namespace neatfx::io::testing
