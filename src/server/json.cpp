// Records to and from the API's JSON, and the escaped answer text (json.h).
#include "server/json.h"

namespace neatfx::server {

std::string effect_url(const std::string& id) { return "/effects/" + id; }

nlohmann::json record_to_json(const gallery::EffectRecord& r) {
    return {{"id", r.id},           {"title", r.title},     {"author", r.author},   {"class", r.effect_class},
            {"parents", r.parents}, {"created", r.created}, {"rating", r.rating},   {"ratings", r.ratings},
            {"url", effect_url(r.id)}};
}

std::optional<gallery::EffectRecord> record_from_json(const nlohmann::json& j) {
    try {
        gallery::EffectRecord r;
        r.id = j.at("id").get<std::string>();
        r.title = j.at("title").get<std::string>();
        r.author = j.at("author").get<std::string>();
        r.effect_class = j.at("class").get<std::string>();
        r.parents = j.at("parents").get<std::vector<std::string>>();
        r.created = j.at("created").get<int64_t>();
        r.rating = j.at("rating").get<double>();
        r.ratings = j.at("ratings").get<int64_t>();
        return r;
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;
    }
}

std::string answer_text(const nlohmann::json& j) {
    const std::string plain = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::string out;
    out.reserve(plain.size());
    for (const char c : plain) {
        switch (c) {
            case '<': out += "\\u003c"; break;
            case '>': out += "\\u003e"; break;
            case '&': out += "\\u0026"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace neatfx::server
