// The effect file: JSON <-> EffectFile with strict, field-naming validation (io/effect_file.h,
// docs/file-format.md), bounded reads and atomic saves.
#include "io/effect_file.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <limits>

#include "io/atomic_write.h"
#include "io/bounded_read.h"
#include "io/genome_json.h"
#include "io/json_fields.h"

namespace neatfx::io {

namespace {

using nlohmann::json;
using fx::EffectSettings;
using fx::Vec3;

constexpr const char* kFormatName = "neatfx.effect";
constexpr size_t kMaxJsonDepth = 32;  ///< deepest nesting the format needs is 4

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    json_fail<EffectFileError>(where, what);
}

std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
}

/// Refuses a non-object and any key not in `allowed` (keys beginning with "x-" too, except at
/// the top level where `allow_x` lets them through).
void require_object(const json& j, const std::string& where,
                    std::initializer_list<const char*> allowed, bool allow_x = false) {
    if (!j.is_object()) fail(where.empty() ? "file" : where, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (allow_x && it.key().rfind("x-", 0) == 0) continue;
        bool known = false;
        for (const char* a : allowed) known = known || it.key() == a;
        if (!known) fail(join(where, it.key()), "unknown field");
    }
}

const json& required(const json& j, const std::string& where, const char* name) {
    const auto it = j.find(name);
    if (it == j.end()) fail(join(where, name), "missing");
    return *it;
}

uint64_t get_u64(const json& j, const std::string& where, uint64_t max) {
    if (!j.is_number_integer()) fail(where, "expected a non-negative integer");
    if (!j.is_number_unsigned() && j.get<int64_t>() < 0) fail(where, "expected a non-negative integer");
    const auto v = j.get<uint64_t>();
    if (v > max) fail(where, std::to_string(v) + " is too large (at most " + std::to_string(max) + ")");
    return v;
}

float get_float(const json& j, const std::string& where) {
    const double d = json_finite<EffectFileError>(j, where);
    if (std::abs(d) > FLT_MAX) fail(where, "out of range for a 32-bit float");
    return static_cast<float>(d);
}

bool get_bool(const json& j, const std::string& where) { return json_bool<EffectFileError>(j, where); }
std::string get_string(const json& j, const std::string& where, size_t max_bytes) {
    return json_string<EffectFileError>(j, where, max_bytes);
}

/// The double that prints as the shortest decimal that reads back as `f` ("0.15", not
/// "0.15000000596046448"), so files stay readable and floats round-trip exactly.
double float_for_json(float f) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    double d = f;
    std::from_chars(buf, r.ptr, d);
    return d;
}

// --- settings: one table, used to write, read and default every field ---------------------

using S = EffectSettings;
struct UintField { const char* name; uint32_t S::*member; };
struct FloatField { const char* name; float S::*member; };
struct Vec3Field { const char* name; Vec3 S::*member; };
struct BoolField { const char* name; bool S::*member; };

constexpr std::array kUintFields = {
    UintField{"max_particles", &S::max_particles},   UintField{"burst_count", &S::burst_count},
    UintField{"beams_per_system", &S::beams_per_system},
    UintField{"control_points", &S::control_points}, UintField{"trail_length", &S::trail_length},
};
constexpr std::array kFloatFields = {
    FloatField{"emission_rate", &S::emission_rate}, FloatField{"burst_interval", &S::burst_interval},
    FloatField{"ttl_min", &S::ttl_min},             FloatField{"ttl_max", &S::ttl_max},
    FloatField{"speed_scale", &S::speed_scale},     FloatField{"max_speed", &S::max_speed},
    FloatField{"particle_size", &S::particle_size}, FloatField{"quad_size", &S::quad_size},
    FloatField{"rise_speed", &S::rise_speed},       FloatField{"trail_interval", &S::trail_interval},
    FloatField{"trail_size", &S::trail_size},
};
constexpr std::array kVec3Fields = {Vec3Field{"shape_size", &S::shape_size},
                                    Vec3Field{"beam_target", &S::beam_target}};
constexpr std::array kBoolFields = {
    BoolField{"beam_pin_ends", &S::beam_pin_ends}, BoolField{"input_age", &S::input_age},
    BoolField{"input_random", &S::input_random},   BoolField{"input_time", &S::input_time},
    BoolField{"output_size", &S::output_size},     BoolField{"output_alpha", &S::output_alpha},
};
constexpr size_t kMaxTextureBytes = 4096;

json settings_to_json(const S& s) {
    json j = json::object();
    for (const auto& f : kUintFields) j[f.name] = s.*f.member;
    for (const auto& f : kFloatFields) j[f.name] = float_for_json(s.*f.member);
    for (const auto& f : kVec3Fields) {
        const Vec3& v = s.*f.member;
        j[f.name] = {{"x", float_for_json(v.x)}, {"y", float_for_json(v.y)}, {"z", float_for_json(v.z)}};
    }
    for (const auto& f : kBoolFields) j[f.name] = s.*f.member;
    j["shape"] = std::string(fx::shape_name(s.shape));
    j["blend"] = std::string(fx::blend_name(s.blend));
    j["texture"] = s.texture;
    return j;
}

/// Reads the fields present in `j` over `s` (the class defaults); refuses unknown fields.
void settings_from_json(const json& j, S& s) {
    const std::string where = "settings";
    if (!j.is_object()) fail(where, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const std::string w = where + "." + key;
        const json& v = it.value();
        bool done = false;
        for (const auto& f : kUintFields)
            if (key == f.name) s.*f.member = static_cast<uint32_t>(get_u64(v, w, UINT32_MAX)), done = true;
        for (const auto& f : kFloatFields)
            if (key == f.name) s.*f.member = get_float(v, w), done = true;
        for (const auto& f : kBoolFields)
            if (key == f.name) s.*f.member = get_bool(v, w), done = true;
        for (const auto& f : kVec3Fields) {
            if (key != f.name) continue;
            require_object(v, w, {"x", "y", "z"});
            Vec3& out = s.*f.member;
            if (v.contains("x")) out.x = get_float(v["x"], w + ".x");
            if (v.contains("y")) out.y = get_float(v["y"], w + ".y");
            if (v.contains("z")) out.z = get_float(v["z"], w + ".z");
            done = true;
        }
        if (done) continue;
        if (key == "shape") {
            const auto shape = fx::shape_from_name(get_string(v, w, 64));
            if (!shape) fail(w, "unknown shape \"" + v.get<std::string>() + "\"");
            s.shape = *shape;
        } else if (key == "blend") {
            const auto blend = fx::blend_from_name(get_string(v, w, 64));
            if (!blend) fail(w, "unknown blend mode \"" + v.get<std::string>() + "\" (additive, alpha)");
            s.blend = *blend;
        } else if (key == "texture") {
            s.texture = get_string(v, w, kMaxTextureBytes);
        } else {
            fail(w, "unknown field");
        }
    }
    if (const std::string err = fx::validate_settings(s); !err.empty())
        throw EffectFileError("settings." + err);
}

// --- lineage, metadata, network -------------------------------------------------------------

std::string get_id(const json& j, const std::string& where) {
    std::string id = get_string(j, where, kMaxIdBytes);
    for (const char c : id) {
        const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        c == '-' || c == '_' || c == '.';
        if (!ok) fail(where, "ids may hold only letters, digits, '-', '_' and '.'");
    }
    return id;
}

EffectLineage lineage_from_json(const json& j) {
    require_object(j, "lineage", {"id", "parents", "generation"});
    EffectLineage l;
    if (j.contains("id")) l.id = get_id(j["id"], "lineage.id");
    if (j.contains("parents")) {
        const json& p = j["parents"];
        if (!p.is_array()) fail("lineage.parents", "expected an array of ids");
        if (p.size() > kMaxParents) fail("lineage.parents", "more than " + std::to_string(kMaxParents) + " parents");
        for (size_t i = 0; i < p.size(); ++i)
            l.parents.push_back(get_id(p[i], "lineage.parents[" + std::to_string(i) + "]"));
    }
    if (j.contains("generation"))
        l.generation = get_u64(j["generation"], "lineage.generation", UINT64_MAX);
    return l;
}

EffectMetadata metadata_from_json(const json& j) {
    require_object(j, "metadata", {"name", "author", "notes"});
    EffectMetadata m;
    if (j.contains("name")) m.name = get_string(j["name"], "metadata.name", kMaxMetadataBytes);
    if (j.contains("author")) m.author = get_string(j["author"], "metadata.author", kMaxMetadataBytes);
    if (j.contains("notes")) m.notes = get_string(j["notes"], "metadata.notes", kMaxMetadataBytes);
    return m;
}

std::string names_text(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
    return "[" + s + "]";
}

void check_names(const json& j, const std::string& where, const std::vector<std::string>& want,
                 const std::string& what) {
    if (!j.is_array()) fail(where, "expected an array of names");
    bool same = j.size() == want.size();
    for (size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_string()) fail(where + "[" + std::to_string(i) + "]", "expected a name");
        same = same && j[i].get_ref<const std::string&>() == want[i];
    }
    if (!same) fail(where, "does not match the " + what + " layout " + names_text(want));
}

// --- versions -------------------------------------------------------------------------------

/// Migrations, the one place older files are brought up to date: kMigrations[v - 1] turns a
/// version-v object into a version v + 1 object (and sets format.version). When the format
/// changes: bump kEffectFormatVersion, append a migration, store a file under tests/io/data/v<N>/.
using Migration = void (*)(json&);
const std::array<Migration, kEffectFormatVersion - 1> kMigrations = {};

/// The format version the object declares; refuses a wrong name and a newer version.
int format_version(const json& j) {
    const json& format = required(j, "", "format");
    require_object(format, "format", {"name", "version"});
    const json& name = required(format, "format", "name");
    if (!name.is_string() || name.get_ref<const std::string&>() != kFormatName)
        fail("format.name", "expected \"neatfx.effect\" (is this an effect file?)");
    const json& version = required(format, "format", "version");
    if (!version.is_number_integer()) fail("format.version", "expected an integer");
    if ((!version.is_number_unsigned() && version.get<int64_t>() < 1) || version.get<uint64_t>() < 1)
        fail("format.version", "expected a version of at least 1");
    const uint64_t v = version.get<uint64_t>();
    if (v > static_cast<uint64_t>(kEffectFormatVersion))
        fail("format.version", "file is format version " + std::to_string(v) +
                                   "; this build reads up to " + std::to_string(kEffectFormatVersion));
    return static_cast<int>(v);
}

EffectFile from_current(const json& j) {
    require_object(j, "", {"format", "class", "settings", "network", "genome", "lineage", "metadata"},
                   /*allow_x=*/true);
    EffectFile f;
    const json& cls = required(j, "", "class");
    if (!cls.is_string()) fail("class", "expected a class name (generic, beam, plane, trail)");
    const auto c = fx::class_from_name(cls.get_ref<const std::string&>());
    if (!c) fail("class", "unknown class \"" + get_string(cls, "class", 64) + "\" (generic, beam, plane, trail)");
    f.effect.cls = *c;
    f.effect.settings = fx::default_settings(*c);
    settings_from_json(required(j, "", "settings"), f.effect.settings);

    const fx::NetworkLayout layout = fx::effect_layout(f.effect);
    const json& net = required(j, "", "network");
    require_object(net, "network", {"inputs", "outputs"});
    const std::string what = std::string(fx::class_name(*c)) + " (with these settings' options)";
    check_names(required(net, "network", "inputs"), "network.inputs", layout.inputs, what);
    check_names(required(net, "network", "outputs"), "network.outputs", layout.outputs, what);

    try {
        f.effect.genome = genome_from_json(required(j, "", "genome"), "genome", /*feed_forward=*/true);
    } catch (const GenomeJsonError& e) {
        throw EffectFileError(e.what());
    }
    if (std::string err = fx::check_layout(f.effect.genome, layout); !err.empty())
        throw EffectFileError(err);
    if (j.contains("lineage")) f.lineage = lineage_from_json(j["lineage"]);
    if (j.contains("metadata")) f.metadata = metadata_from_json(j["metadata"]);
    if (std::string err = fx::check_effect(f.effect); !err.empty()) throw EffectFileError(err);
    return f;
}

/// Where a key goes in written text: the order of docs/file-format.md (header, then the
/// settings in EffectSettings order, the genome's own order); unknown keys last, alphabetically.
int key_rank(const std::string& key) {
    static const std::vector<std::string> order = [] {
        std::vector<std::string> o = {"format", "name", "version", "class", "settings"};
        for (const char* k : {"max_particles", "emission_rate", "burst_count", "burst_interval",
                              "ttl_min", "ttl_max", "shape", "shape_size", "x", "y", "z",
                              "speed_scale", "max_speed", "particle_size", "blend", "texture",
                              "beam_target", "beams_per_system", "control_points", "beam_pin_ends",
                              "quad_size", "rise_speed", "trail_length", "trail_interval",
                              "trail_size", "input_age", "input_random", "input_time",
                              "output_size", "output_alpha"})
            o.emplace_back(k);
        for (const char* k : {"network", "inputs", "outputs", "genome", "hidden_activation",
                              "output_activation", "per_node_activation", "nodes", "id", "kind",
                              "activation", "connections", "innovation", "in", "out", "weight",
                              "enabled", "lineage", "parents", "generation", "metadata", "author",
                              "notes"})
            o.emplace_back(k);
        return o;
    }();
    const auto it = std::find(order.begin(), order.end(), key);
    return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

/// `j` with every object's keys in key_rank order, for readable text.
nlohmann::ordered_json in_file_order(const json& j) {
    if (j.is_array()) {
        nlohmann::ordered_json a = nlohmann::ordered_json::array();
        for (const auto& v : j) a.push_back(in_file_order(v));
        return a;
    }
    if (!j.is_object()) return nlohmann::ordered_json(j);
    std::vector<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
    std::stable_sort(keys.begin(), keys.end(), [](const std::string& a, const std::string& b) {
        return key_rank(a) < key_rank(b);
    });
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (const auto& k : keys) o[k] = in_file_order(j.at(k));
    return o;
}

}  // namespace

json effect_to_json(const EffectFile& f) {
    const fx::NetworkLayout layout = fx::effect_layout(f.effect);
    return {{"format", {{"name", kFormatName}, {"version", kEffectFormatVersion}}},
            {"class", std::string(fx::class_name(f.effect.cls))},
            {"settings", settings_to_json(f.effect.settings)},
            {"network", {{"inputs", layout.inputs}, {"outputs", layout.outputs}}},
            {"genome", genome_to_json(f.effect.genome)},
            {"lineage", {{"id", f.lineage.id}, {"parents", f.lineage.parents},
                         {"generation", f.lineage.generation}}},
            {"metadata", {{"name", f.metadata.name}, {"author", f.metadata.author},
                          {"notes", f.metadata.notes}}}};
}

EffectFile effect_from_json(const json& j) {
    if (!j.is_object()) fail("file", "expected a JSON object");
    const int version = format_version(j);
    if (version == kEffectFormatVersion) return from_current(j);
    json migrated = j;
    for (int v = version; v < kEffectFormatVersion; ++v) kMigrations[static_cast<size_t>(v - 1)](migrated);
    return from_current(migrated);
}

std::string effect_to_text(const EffectFile& f) {
    return in_file_order(effect_to_json(f)).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

EffectFile effect_from_text(std::string_view text) {
    if (text.size() > kMaxEffectFileBytes)
        fail("file", std::to_string(text.size()) + " bytes is larger than the limit of " +
                         std::to_string(kMaxEffectFileBytes));
    if (json_nesting_depth(text, kMaxJsonDepth) > kMaxJsonDepth)
        fail("file", "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    json j;
    try {
        j = json::parse(text);
    } catch (const json::out_of_range& e) {
        // A number too large for a double (1e999): say where, since no field path exists yet.
        const std::string what = e.what();
        const size_t q = what.find('\'');
        const size_t q2 = q == std::string::npos ? q : what.find('\'', q + 1);
        if (q2 == std::string::npos) fail("file", "not valid JSON: " + what);
        const std::string token = what.substr(q + 1, q2 - q - 1);
        const size_t at = text.find(token);
        const size_t line =
            at == std::string_view::npos ? 0 : 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        fail("file", "line " + std::to_string(line) + ": " + token.substr(0, 64) +
                         " is not a finite number");
    } catch (const json::exception& e) {
        fail("file", std::string("not valid JSON: ") + e.what());
    }
    return effect_from_json(j);
}

EffectFile load_effect(const std::filesystem::path& path) {
    std::string text;
    if (std::string err = read_file_bounded(path, kMaxEffectFileBytes, "an effect file", text); !err.empty())
        throw EffectFileError(err);
    try {
        return effect_from_text(text);
    } catch (const EffectFileError& e) {
        throw EffectFileError(path.string() + ": " + e.what());
    }
}

void save_effect(const std::filesystem::path& path, const EffectFile& f) {
    if (std::string err = write_file_atomic(path, effect_to_text(f)); !err.empty())
        throw EffectFileError(err);
}

std::string new_effect_id(Rng& rng) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng.next()));
    return buf;
}

}  // namespace neatfx::io
