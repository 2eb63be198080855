// The API's JSON: an effect record as the server writes it and the client reads it back, and
// the text of an answer with <, > and & written as \u escapes, so an answer is inert even if
// a browser were to read it as HTML.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gallery/record.h"

namespace neatfx::server {

/// {"id", "title", "author", "class", "parents", "created", "rating", "ratings", "url"}.
nlohmann::json record_to_json(const gallery::EffectRecord& record);
/// The record from record_to_json's object; nullopt if a field is missing or of the wrong type.
std::optional<gallery::EffectRecord> record_from_json(const nlohmann::json& j);
/// "/effects/ID": the page of an effect.
std::string effect_url(const std::string& id);
/// `j` as compact text, with <, > and & as \u003c, \u003e, \u0026 (they only occur in strings).
std::string answer_text(const nlohmann::json& j);

}  // namespace neatfx::server
