// The session file: JSON <-> Session with strict, field-naming validation (iec/session_file.h).
#include "iec/session_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <tuple>
#include <utility>

#include "evo/pins.h"
#include "fx/effect.h"
#include "fx/layout.h"
#include "fx/settings_schema.h"
#include "io/atomic_write.h"
#include "io/bounded_read.h"
#include "io/effect_file.h"
#include "io/json_fields.h"
#include "neat/activation.h"
#include "neat/markings.h"

namespace neatfx::iec {

namespace {

using nlohmann::json;

constexpr const char* kFormatName = "neatfx.session";
constexpr size_t kMaxJsonDepth = 32;             ///< the format needs about 9

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    io::json_fail<SessionFileError>(where, what);
}

std::string at(const std::string& where, size_t i) { return where + "[" + std::to_string(i) + "]"; }
std::string dot(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

/// An object with exactly these keys (top level: "x-" keys ignored).
void require_keys(const json& j, const std::string& where, std::initializer_list<const char*> keys,
                  bool allow_x = false) {
    if (!j.is_object()) fail(where.empty() ? "file" : where, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (allow_x && it.key().rfind("x-", 0) == 0) continue;
        if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; }))
            fail(dot(where, it.key().c_str()), "unknown field");
    }
    for (const char* k : keys)
        if (!j.contains(k)) fail(dot(where, k), "missing");
}

int64_t get_int(const json& j, const std::string& where, int64_t lo, int64_t hi) {
    if (!j.is_number_integer()) fail(where, "expected an integer");
    if (j.is_number_unsigned() && j.get<uint64_t>() > static_cast<uint64_t>(hi))
        fail(where, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    const int64_t v = j.get<int64_t>();
    if (v < lo || v > hi)
        fail(where, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

double get_double(const json& j, const std::string& where) { return io::json_finite<SessionFileError>(j, where); }
bool get_bool(const json& j, const std::string& where) { return io::json_bool<SessionFileError>(j, where); }
std::string get_string(const json& j, const std::string& where, size_t max_bytes) {
    return io::json_string<SessionFileError>(j, where, max_bytes);
}

const json& get_array(const json& j, const std::string& where, size_t max_size) {
    if (!j.is_array()) fail(where, "expected an array");
    if (j.size() > max_size) fail(where, "more than " + std::to_string(max_size) + " entries");
    return j;
}

std::vector<int> get_ints(const json& j, const std::string& where, size_t max_size, int64_t lo, int64_t hi) {
    std::vector<int> out;
    const json& a = get_array(j, where, max_size);
    for (size_t i = 0; i < a.size(); ++i) out.push_back(static_cast<int>(get_int(a[i], at(where, i), lo, hi)));
    return out;
}

// --- evolution settings ---------------------------------------------------------------------

using M = neat::MutationSettings;
struct MutField { const char* name; double M::*member; };
constexpr MutField kMutFields[] = {
    {"weight_mutate_prob", &M::weight_mutate_prob},     {"weight_perturb_prob", &M::weight_perturb_prob},
    {"weight_perturb_power", &M::weight_perturb_power}, {"weight_replace_range", &M::weight_replace_range},
    {"weight_limit", &M::weight_limit},                 {"add_connection_prob", &M::add_connection_prob},
    {"add_node_prob", &M::add_node_prob},               {"toggle_enable_prob", &M::toggle_enable_prob},
    {"activation_change_prob", &M::activation_change_prob},
    {"node_activation_prob", &M::node_activation_prob}, {"output_activation_prob", &M::output_activation_prob},
};

json evolution_to_json(const EvolutionSettings& e) {
    json j = json::object();
    for (const auto& f : kMutFields) j[f.name] = e.mutation.*f.member;
    j["add_connection_tries"] = e.mutation.add_connection_tries;
    json acts = json::array();
    for (const auto a : e.mutation.allowed_activations) acts.push_back(std::string(neat::activation_name(a)));
    j["allowed_activations"] = std::move(acts);
    j["strength"] = e.strength;
    j["refine"] = e.refine;
    j["refine_power"] = e.refine_power;
    j["keep_parent"] = e.keep_parent;
    return j;
}

EvolutionSettings evolution_from_json(const json& j) {
    const std::string w = "evolution";
    require_keys(j, w, {"weight_mutate_prob", "weight_perturb_prob", "weight_perturb_power",
                        "weight_replace_range", "weight_limit", "add_connection_prob", "add_node_prob",
                        "toggle_enable_prob", "activation_change_prob", "node_activation_prob",
                        "output_activation_prob", "add_connection_tries", "allowed_activations", "strength", "refine",
                        "refine_power", "keep_parent"});
    EvolutionSettings e;
    for (const auto& f : kMutFields) e.mutation.*f.member = get_double(j[f.name], dot(w, f.name));
    e.mutation.add_connection_tries =
        static_cast<int>(get_int(j["add_connection_tries"], dot(w, "add_connection_tries"), 1, 1000));
    const std::string wa = dot(w, "allowed_activations");
    const json& acts = get_array(j["allowed_activations"], wa, neat::kActivationCount);
    e.mutation.allowed_activations.clear();
    for (size_t i = 0; i < acts.size(); ++i) {
        const auto a = neat::activation_from_name(get_string(acts[i], at(wa, i), 64));
        if (!a) fail(at(wa, i), "unknown activation \"" + acts[i].get<std::string>() + "\"");
        e.mutation.allowed_activations.push_back(*a);
    }
    e.strength = get_double(j["strength"], dot(w, "strength"));
    e.refine = get_bool(j["refine"], dot(w, "refine"));
    e.refine_power = get_double(j["refine_power"], dot(w, "refine_power"));
    e.keep_parent = get_bool(j["keep_parent"], dot(w, "keep_parent"));
    return e;
}

// --- class and settings: through the effect file's own reader -----------------------------------

std::pair<fx::EffectClass, fx::EffectSettings> class_settings_from_json(const json& cls_j, const json& s_j) {
    if (!cls_j.is_string()) fail("class", "expected a class name (generic, beam, plane, trail)");
    const auto cls = fx::class_from_name(cls_j.get_ref<const std::string&>());
    if (!cls) fail("class", "unknown class \"" + get_string(cls_j, "class", 64) + "\" (generic, beam, plane, trail)");
    fx::EffectSettings settings = fx::default_settings(*cls);
    try {
        io::settings_from_json(s_j, settings);
    } catch (const io::EffectFileError& e) {
        throw SessionFileError(e.what());
    }
    if (std::string err = fx::validate_settings(settings); !err.empty()) throw SessionFileError("settings." + err);
    return {*cls, settings};
}

// --- rng ---------------------------------------------------------------------------------------

json rng_to_json(const Rng& rng) {
    json a = json::array();
    for (const uint64_t word : rng.s) {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(word));
        a.push_back(buf);
    }
    return a;
}

Rng rng_from_json(const json& j) {
    if (!j.is_array() || j.size() != 4) fail("rng", "expected an array of 4 strings of 16 hex digits");
    Rng rng;
    for (size_t i = 0; i < 4; ++i) {
        const std::string s = get_string(j[i], at("rng", i), 16);
        uint64_t v = 0;
        if (s.size() != 16) fail(at("rng", i), "expected 16 hex digits");
        for (const char c : s) {
            const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
            if (d < 0) fail(at("rng", i), "expected 16 lower-case hex digits");
            v = v << 4 | static_cast<uint64_t>(d);
        }
        rng.s[i] = v;
    }
    return rng;
}

// --- generations ------------------------------------------------------------------------------

// --- pins (version 4; older files have none) ----------------------------------------------------

/// [{"key": "velocity_frame", "value": "cylinder"}, ...]: each value as the effect file writes
/// its row (io::field_to_json: a Choice by name, a Flag as true or false).
json pins_to_json(const evo::Pins& pins, fx::EffectClass cls) {
    json a = json::array();
    for (const evo::Pin& p : pins) {
        fx::EffectSettings s = fx::default_settings(cls);
        fx::set_field_value(s, *p.field, p.value);
        a.push_back({{"key", std::string(p.field->key)}, {"value", io::field_to_json(s, *p.field)}});
    }
    return a;
}

/// The pins of a generation; their rows and ranges are checked by Session::restore.
evo::Pins pins_from_json(const json& j, const std::string& where) {
    evo::Pins out;
    const json& a = get_array(j, where, fx::settings_schema().size());
    for (size_t k = 0; k < a.size(); ++k) {
        const std::string w = at(where, k);
        require_keys(a[k], w, {"key", "value"});
        const std::string key = get_string(a[k]["key"], dot(w, "key"), 64);
        const fx::SettingField* f = fx::find_setting(key);
        if (f == nullptr || f->type == fx::FieldType::Text) fail(dot(w, "key"), "unknown setting \"" + key + "\"");
        fx::EffectSettings s;
        try {
            io::field_from_json(a[k]["value"], dot(w, "value"), *f, s);
        } catch (const io::EffectFileError& e) {
            throw SessionFileError(e.what());
        }
        out.push_back({f, fx::field_value(s, *f)});
    }
    return out;
}

/// A generation's object with "candidates" null: the caller fills it in (session_to_json) or
/// splices in cached text (SessionTextCache).
json generation_head_json(const Generation& g) {
    json j = json::object();
    j["parent"] = g.parent;
    j["origin"] = std::string(origin_name(g.origin));
    j["bred_from"] = g.bred_from;
    j["selection"] = g.selection;
    j["rejected"] = g.rejected;
    j["source"] = g.source;
    j["pins"] = pins_to_json(g.pins, g.candidates[0].effect->cls);
    j["candidates"] = nullptr;
    return j;
}

json candidates_to_json(const std::array<evo::EffectAsset, kCandidates>& candidates) {
    json cands = json::array();
    for (const auto& c : candidates) cands.push_back(io::effect_to_json(c));
    return cands;
}

Generation generation_from_json(const json& j, const std::string& w, size_t count,
                                std::optional<uint64_t> legacy_salt) {
    require_keys(j, w, {"parent", "origin", "bred_from", "selection", "rejected", "source", "pins", "candidates"});
    Generation g;
    g.parent = static_cast<int>(get_int(j["parent"], dot(w, "parent"), -1, static_cast<int64_t>(count)));
    const auto origin = origin_from_name(get_string(j["origin"], dot(w, "origin"), 64));
    if (!origin) fail(dot(w, "origin"), "expected random, offspring, seed, edit or search");
    g.origin = *origin;
    g.bred_from = get_ints(j["bred_from"], dot(w, "bred_from"), kCandidates, 0, kCandidates - 1);
    g.selection = get_ints(j["selection"], dot(w, "selection"), kCandidates, 0, kCandidates - 1);
    g.rejected = get_ints(j["rejected"], dot(w, "rejected"), kCandidates, 0, kCandidates - 1);
    g.source = get_string(j["source"], dot(w, "source"), kMaxSourceBytes);
    g.pins = pins_from_json(j["pins"], dot(w, "pins"));
    const std::string wc = dot(w, "candidates");
    const json& cands = j["candidates"];
    if (!cands.is_array() || cands.size() != kCandidates) fail(wc, "expected an array of 9 effects");
    for (size_t k = 0; k < cands.size(); ++k) {
        try {
            g.candidates[k] = io::effect_from_json(cands[k], legacy_salt);
        } catch (const io::EffectFileError& e) {
            fail(at(wc, k), e.what());
        }
    }
    return g;
}

// --- favourites (version 3; older files have none) ---------------------------------------------

json favourites_to_json(const std::vector<Favourite>& favourites) {
    json a = json::array();
    for (const Favourite& f : favourites) a.push_back({{"generation", f.generation}, {"slot", f.slot}, {"name", f.name}});
    return a;
}

std::vector<Favourite> favourites_from_json(const json& j, size_t generations) {
    std::vector<Favourite> out;
    const json& a = get_array(j, "favourites", kMaxGenerations);
    for (size_t k = 0; k < a.size(); ++k) {
        const std::string w = at("favourites", k);
        require_keys(a[k], w, {"generation", "slot", "name"});
        Favourite f;
        f.generation = static_cast<int>(get_int(a[k]["generation"], dot(w, "generation"), 0,
                                                std::max<int64_t>(0, static_cast<int64_t>(generations) - 1)));
        f.slot = static_cast<int>(get_int(a[k]["slot"], dot(w, "slot"), 0, kCandidates - 1));
        f.name = get_string(a[k]["name"], dot(w, "name"), evo::kMaxMetadataBytes);
        out.push_back(std::move(f));
    }
    return out;
}

// --- gallery links (version 6; older files have none) -------------------------------------------

std::map<std::string, std::string> gallery_ids_from_json(const json& j) {
    if (!j.is_object()) fail("gallery_ids", "expected an object of lineage id: gallery id");
    if (j.size() > kMaxGalleryIds) fail("gallery_ids", "more than " + std::to_string(kMaxGalleryIds) + " links");
    std::map<std::string, std::string> out;
    for (const auto& [lineage, id] : j.items()) {
        const std::string w = "gallery_ids." + clean_text(lineage, 40);
        if (lineage.empty() || !evo::valid_effect_id(lineage)) fail(w, "the key is not a lineage id");
        const std::string gallery_id = get_string(id, w, evo::kMaxIdBytes);
        if (gallery_id.empty() || !evo::valid_effect_id(gallery_id)) fail(w, "not a gallery id");
        out[lineage] = gallery_id;
    }
    return out;
}

/// The session's object with "generations" null (see generation_head_json).
json session_head_json(const SessionState& s) {
    json j = {{"format", {{"name", kFormatName}, {"version", kSessionFormatVersion}}},
            {"class", std::string(fx::class_name(s.cls))},
            {"settings", io::settings_to_json(s.settings)},
            {"evolution", evolution_to_json(s.evolution)},
            {"rng", rng_to_json(s.rng)},
            {"current", s.current},
            {"undo", s.undo},
            {"redo", s.redo},
            {"generations", nullptr}};
    j["favourites"] = favourites_to_json(s.favourites);
    j["gallery_ids"] = s.gallery_ids;
    return j;
}

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

/// A key that came in with a newer format: an older generation gains `key` as an empty list
/// (having it already is an unknown field of its version, `why`). Skips what is not an object.
void add_generation_list(json& j, const char* key, const char* why) {
    if (!j["generations"].is_array()) return;
    for (size_t i = 0; i < j["generations"].size(); ++i) {
        json& g = j["generations"][i];
        if (!g.is_object()) continue;
        if (g.contains(key)) fail(dot(at("generations", i), key), std::string("unknown field (") + why + ")");
        g[key] = json::array();
    }
}

/// Version 3 -> 4: a generation also holds the designer's rejections ("Not this", slots in
/// order); an older one had none, so it gains an empty list (a "rejected" key in it is an
/// unknown field of its version). Leaves what is not an object for the reader to refuse by name.
void migrate_3_to_4(json& j) { add_generation_list(j, "rejected", "format 3 had no rejections"); }

/// Version 4 -> 5: pins came in, each generation's (an older session has none), and the
/// evolution settings' output_activation_prob, which older versions did not save: such a session
/// bred with the default, so it gets evo::kOutputActivationRate. Leaves what is not an object
/// for the reader to refuse by name.
void migrate_4_to_5(json& j) {
    if (j["evolution"].is_object()) {
        if (j["evolution"].contains("output_activation_prob"))
            fail("evolution.output_activation_prob", "unknown field (format 4 did not save it)");
        j["evolution"]["output_activation_prob"] = evo::kOutputActivationRate;
    }
    add_generation_list(j, "pins", "format 4 had no pins");
}

/// Version 5 -> 6: the gallery links came in (lineage id -> gallery id, editor "Branch of"); an
/// older session has none.
void migrate_5_to_6(json& j) {
    if (j.contains("gallery_ids")) fail("gallery_ids", "unknown field (format 5 had no gallery links)");
    j["gallery_ids"] = json::object();
}

/// Appends `object` as dump() writes it (compact, keys in the object's sorted order), with the
/// text `fill(out)` appends in place of the value of key `hole`.
template <class Fill>
void append_object_with_hole(std::string& out, const json& object, const char* hole, Fill&& fill) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : object.items()) {
        if (!first) out += ',';
        first = false;
        out += dump(json(key));
        out += ':';
        if (key == hole) fill(out);
        else out += dump(value);
    }
    out += '}';
}

/// Reads a session of the newest format (an older one migrated first; `version` is the file's:
/// versions before 3 have no favourites, `legacy_salt` renames a version-1 file's hidden nodes).
Session read_session(const json& j, int64_t version, std::optional<uint64_t> legacy_salt) {
    SessionState st;
    std::tie(st.cls, st.settings) = class_settings_from_json(j["class"], j["settings"]);
    st.evolution = evolution_from_json(j["evolution"]);
    st.rng = rng_from_json(j["rng"]);
    const json& gens = get_array(j["generations"], "generations", kMaxGenerations);
    if (gens.empty()) fail("generations", "a session holds at least one generation");
    const auto n = static_cast<int64_t>(gens.size());
    for (size_t i = 0; i < gens.size(); ++i)
        st.generations.push_back(generation_from_json(gens[i], at("generations", i), gens.size(), legacy_salt));
    st.current = static_cast<int>(get_int(j["current"], "current", 0, std::max<int64_t>(0, n - 1)));
    st.undo = get_ints(j["undo"], "undo", kMaxUndo, 0, std::max<int64_t>(0, n - 1));
    st.redo = get_ints(j["redo"], "redo", kMaxUndo, 0, std::max<int64_t>(0, n - 1));
    if (version >= 3) st.favourites = favourites_from_json(j["favourites"], gens.size());
    st.gallery_ids = gallery_ids_from_json(j["gallery_ids"]);
    std::string err;
    std::optional<Session> session = Session::restored(std::move(st), &err);
    if (!session) throw SessionFileError(err);
    return std::move(*session);
}

}  // namespace

json session_to_json(const Session& session) {
    const SessionState& s = session.state();
    json j = session_head_json(s);
    json& gens = j["generations"] = json::array();
    for (const auto& g : s.generations) {
        json& gj = gens.emplace_back(generation_head_json(g));
        gj["candidates"] = candidates_to_json(g.candidates);
    }
    return j;
}

Session session_from_json(const json& j) {
    if (!j.is_object()) fail("file", "expected a JSON object");
    const auto fmt = j.find("format");
    if (fmt == j.end()) fail("format", "missing");
    require_keys(*fmt, "format", {"name", "version"});
    if (!(*fmt)["name"].is_string() || (*fmt)["name"].get_ref<const std::string&>() != kFormatName)
        fail("format.name", "expected \"neatfx.session\" (is this a session file?)");
    const int64_t version = get_int((*fmt)["version"], "format.version", 1, INT64_MAX);
    if (version > kSessionFormatVersion)
        fail("format.version", "file is format version " + std::to_string(version) +
                                   "; this build reads up to " + std::to_string(kSessionFormatVersion));
    // Version 1 also held an innovation history, which content-derived markings made
    // unnecessary (neat/markings.h): it is dropped, and its effects' hidden nodes are renamed
    // into one namespace for the whole session (its generator state), so they keep aligning.
    std::optional<uint64_t> legacy_salt;
    if (version == 1) {
        require_keys(j, "", {"format", "class", "settings", "evolution", "history", "rng",
                             "generations", "current", "undo", "redo"}, /*allow_x=*/true);
        legacy_salt = neat::text_hash(dump(j["rng"]));
    } else if (version == 2) {  // version 3 added the favourites: a version-2 file has none
        require_keys(j, "", {"format", "class", "settings", "evolution", "rng", "generations",
                             "current", "undo", "redo"}, /*allow_x=*/true);
    } else if (version < 6) {  // version 6 added the gallery links
        require_keys(j, "", {"format", "class", "settings", "evolution", "rng", "generations",
                             "current", "undo", "redo", "favourites"}, /*allow_x=*/true);
    } else {
        require_keys(j, "", {"format", "class", "settings", "evolution", "rng", "generations",
                             "current", "undo", "redo", "favourites", "gallery_ids"}, /*allow_x=*/true);
    }
    if (version == kSessionFormatVersion) return read_session(j, version, legacy_salt);
    json migrated = j;  // an older format is brought to the newest first, on a copy
    if (version < 4) migrate_3_to_4(migrated);
    if (version < 5) migrate_4_to_5(migrated);
    migrate_5_to_6(migrated);
    return read_session(migrated, version, legacy_salt);
}

std::string session_to_text(const Session& session) { return dump(session_to_json(session)) + "\n"; }

std::string SessionTextCache::text(const Session& session) {
    const SessionState& s = session.state();
    entries_.resize(s.generations.size());
    reused_ = 0;
    // Redo what changed: a generation whose candidates differ from the cached copy (a restore
    // can replace them all) and always the current one, the only one edits touch, so even a
    // change that compares equal (0.0 becoming -0.0) is written as it is.
    for (size_t i = 0; i < s.generations.size(); ++i) {
        const Generation& g = s.generations[i];
        Entry& e = entries_[i];
        if (!e.text.empty() && static_cast<int>(i) != s.current && e.candidates == g.candidates) {
            ++reused_;
            continue;
        }
        e.candidates = g.candidates;
        e.text = dump(candidates_to_json(g.candidates));
    }
    size_t bytes = 4096;
    for (const Entry& e : entries_) bytes += e.text.size() + 256;
    std::string out;
    out.reserve(bytes);
    append_object_with_hole(out, session_head_json(s), "generations", [&](std::string& o) {
        o += '[';
        for (size_t i = 0; i < s.generations.size(); ++i) {
            if (i > 0) o += ',';
            append_object_with_hole(o, generation_head_json(s.generations[i]), "candidates",
                                    [&](std::string& oc) { oc += entries_[i].text; });
        }
        o += ']';
    });
    out += '\n';
    return out;
}

Session session_from_text(std::string_view text) {
    if (text.size() > kMaxSessionFileBytes)
        fail("file", std::to_string(text.size()) + " bytes is larger than the limit of " +
                         std::to_string(kMaxSessionFileBytes));
    if (io::json_nesting_depth(text, kMaxJsonDepth) > kMaxJsonDepth)
        fail("file", "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        fail("file", std::string("not valid JSON (truncated?): ") + e.what());
    }
    return session_from_json(j);
}

void save_session(const std::filesystem::path& path, const Session& session) {
    SessionTextCache cache;
    save_session(path, session, cache);
}

std::string session_size_error(const std::filesystem::path& path, size_t bytes) {
    if (bytes <= kMaxSessionFileBytes) return "";
    return path.string() + ": the session is " + std::to_string(bytes >> 20) + " MiB, over the " +
           std::to_string(kMaxSessionFileBytes >> 20) +
           " MiB a session file may hold; save the effect and open it in a new session";
}

void save_session(const std::filesystem::path& path, const Session& session, SessionTextCache& cache) {
    const std::string text = cache.text(session);
    if (std::string err = session_size_error(path, text.size()); !err.empty()) throw SessionFileError(err);
    if (std::string err = io::write_file_atomic(path, text); !err.empty())
        throw SessionFileError(err);
}

Session load_session(const std::filesystem::path& path) {
    std::string text;
    if (std::string err = io::read_file_bounded(path, kMaxSessionFileBytes, "a session file", text); !err.empty())
        throw SessionFileError(err);
    try {
        return session_from_text(text);
    } catch (const SessionFileError& e) {
        throw SessionFileError(path.string() + ": " + e.what());
    }
}

}  // namespace neatfx::iec
