// The effect file: JSON <-> evo::EffectAsset with strict, field-naming validation
// (io/effect_file.h, docs/file-format.md), the migrations, bounded reads and atomic saves.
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
#include <unordered_map>

#include "io/atomic_write.h"
#include "io/bounded_read.h"
#include "io/genome_json.h"
#include "io/json_fields.h"
#include "fx/settings_schema.h"
#include "neat/markings.h"

namespace neatfx::io {

namespace {

using nlohmann::json;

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

// --- settings: written and read from the schema table ---------------------------------------

/// "shape_size.x" -> {"shape_size", "x"}; "ttl_min" -> {"ttl_min", ""}.
std::pair<std::string_view, std::string_view> split_key(std::string_view key) {
    const size_t dot = key.find('.');
    if (dot == std::string_view::npos) return {key, {}};
    return {key.substr(0, dot), key.substr(dot + 1)};
}

}  // namespace

json field_to_json(const fx::EffectSettings& s, const fx::SettingField& f) {
    switch (f.type) {
        case fx::FieldType::Count: return s.*f.count;
        case fx::FieldType::Number: return float_for_json(static_cast<float>(fx::field_value(s, f)));
        case fx::FieldType::Flag: return s.*f.flag;
        case fx::FieldType::Choice: {
            const auto i = static_cast<size_t>(f.get_choice(s));
            return i < f.choices.size() ? std::string(f.choices[i]) : std::string("?");
        }
        case fx::FieldType::Text: return s.*f.text;
    }
    return nullptr;
}

void field_from_json(const json& v, const std::string& w, const fx::SettingField& f,
                     fx::EffectSettings& s) {
    switch (f.type) {
        case fx::FieldType::Count:
            s.*f.count = static_cast<uint32_t>(get_u64(v, w, UINT32_MAX));
            return;
        case fx::FieldType::Number: fx::set_field_value(s, f, get_float(v, w)); return;
        case fx::FieldType::Flag: s.*f.flag = get_bool(v, w); return;
        case fx::FieldType::Choice: {
            const std::string name = get_string(v, w, 64);
            for (size_t i = 0; i < f.choices.size(); ++i)
                if (f.choices[i] == name) return f.set_choice(s, static_cast<int>(i));
            std::string names;
            for (std::string_view n : f.choices) names += (names.empty() ? "" : ", ") + std::string(n);
            fail(w, "unknown " + std::string(f.key) + " \"" + name + "\" (" + names + ")");
        }
        case fx::FieldType::Text: s.*f.text = get_string(v, w, static_cast<size_t>(f.hi)); return;
    }
}

json settings_to_json(const fx::EffectSettings& s) {
    json j = json::object();
    for (const fx::SettingField& f : fx::settings_schema()) {
        const auto [name, part] = split_key(f.key);
        if (part.empty()) j[std::string(name)] = field_to_json(s, f);
        else j[std::string(name)][std::string(part)] = field_to_json(s, f);
    }
    return j;
}

void settings_from_json(const json& j, fx::EffectSettings& s) {
    const std::string where = "settings";
    if (!j.is_object()) fail(where, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const std::string w = where + "." + key;
        if (const fx::SettingField* f = fx::find_setting(key)) {
            field_from_json(it.value(), w, *f, s);
            continue;
        }
        // An object of components ("shape_size": {"x": ...}); each part optional.
        bool known = false;
        for (const fx::SettingField& f : fx::settings_schema()) known = known || split_key(f.key).first == key;
        if (!known) fail(w, "unknown field");
        if (!it.value().is_object()) fail(w, "expected an object");
        for (auto c = it.value().begin(); c != it.value().end(); ++c) {
            const fx::SettingField* f = fx::find_setting(key + "." + c.key());
            if (!f) fail(w + "." + c.key(), "unknown field");
            field_from_json(c.value(), w + "." + c.key(), *f, s);
        }
    }
}

namespace {

// --- lineage, metadata, network -------------------------------------------------------------

std::string get_id(const json& j, const std::string& where) {
    std::string id = get_string(j, where, evo::kMaxIdBytes);
    if (!evo::valid_effect_id(id)) fail(where, "ids may hold only letters, digits, '-', '_' and '.'");
    return id;
}

evo::Lineage lineage_from_json(const json& j) {
    require_object(j, "lineage", {"id", "parents", "generation"});
    evo::Lineage l;
    if (j.contains("id")) l.id = get_id(j["id"], "lineage.id");
    if (j.contains("parents")) {
        const json& p = j["parents"];
        if (!p.is_array()) fail("lineage.parents", "expected an array of ids");
        if (p.size() > evo::kMaxParents)
            fail("lineage.parents", "more than " + std::to_string(evo::kMaxParents) + " parents");
        for (size_t i = 0; i < p.size(); ++i)
            l.parents.push_back(get_id(p[i], "lineage.parents[" + std::to_string(i) + "]"));
    }
    if (j.contains("generation"))
        l.generation = get_u64(j["generation"], "lineage.generation", UINT64_MAX);
    return l;
}

evo::Metadata metadata_from_json(const json& j) {
    require_object(j, "metadata", {"name", "author", "notes"});
    evo::Metadata m;
    constexpr size_t kMax = evo::kMaxMetadataBytes;
    if (j.contains("name")) m.name = get_string(j["name"], "metadata.name", kMax);
    if (j.contains("author")) m.author = get_string(j["author"], "metadata.author", kMax);
    if (j.contains("notes")) m.notes = get_string(j["notes"], "metadata.notes", kMax);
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

/// Version 1 -> 2: the settings of version 2 that version 1 lacked, at the values that keep the
/// effect's look; and content-derived markings (neat/markings.h). Input, bias and output nodes get
/// the ids of their names (network.inputs / outputs give the names, genome order the columns),
/// hidden nodes are renamed into the namespace `salt`, every innovation is recomputed from its
/// endpoints, and the genome is written as genome version 2. An object whose network or genome
/// is malformed is left for from_current to refuse with its usual message.
void migrate_1_to_2(json& j, std::optional<uint64_t> salt) {
    j["format"]["version"] = 2;
    // Settings version 2 added with defaults that change the look (life curves): a version-1
    // effect had none, so it gets the values that keep it as it was.
    if (const auto settings = j.find("settings"); settings != j.end() && settings->is_object()) {
        for (const auto& [key, value] : {std::pair<const char*, json>{"fade_in", 0.0}, {"fade_out", 0.0},
                                         {"size_start", 1.0}, {"size_end", 1.0}, {"gravity", 0.0},
                                         {"beam_curve", "bezier"}, {"output_rise", false},
                                         {"velocity_frame", "cartesian"}})
            (*settings)[key] = value;
    }
    const auto net = j.find("network");
    const auto genome_it = j.find("genome");
    if (net == j.end() || genome_it == j.end() || !net->is_object()) return;
    auto names = [&](const char* key) {
        std::vector<std::string> out;
        const auto it = net->find(key);
        if (it == net->end() || !it->is_array()) return out;
        for (const auto& n : *it)
            if (n.is_string()) out.push_back(n.get<std::string>());
        return out;
    };
    const std::vector<std::string> inputs = names("inputs"), outputs = names("outputs");
    neat::Genome g;
    try {
        g = genome_from_json(*genome_it, "genome", /*feed_forward=*/false);
    } catch (const GenomeJsonError& e) {
        throw EffectFileError(e.what());
    }
    if (!salt) {
        const auto lineage = j.find("lineage");
        const bool has_id = lineage != j.end() && lineage->is_object() && lineage->contains("id") &&
                            (*lineage)["id"].is_string() && !(*lineage)["id"].get<std::string>().empty();
        salt = neat::text_hash(has_id ? (*lineage)["id"].get<std::string>() : genome_it->dump());
    }
    std::unordered_map<neat::NodeId, neat::NodeId> rename;
    size_t in_k = 0, out_k = 0;
    for (auto& n : g.nodes) {
        neat::NodeId to = neat::legacy_node_id(*salt, n.id);
        if (n.kind == neat::NodeKind::Input && in_k < inputs.size())
            to = neat::io_node_id(n.kind, inputs[in_k++]);
        else if (n.kind == neat::NodeKind::Output && out_k < outputs.size())
            to = neat::io_node_id(n.kind, outputs[out_k++]);
        else if (n.kind == neat::NodeKind::Bias)
            to = neat::io_node_id(n.kind, "bias");
        rename[n.id] = to;
        n.id = to;
    }
    for (auto& c : g.connections) {
        c.in = rename.at(c.in);
        c.out = rename.at(c.out);
    }
    neat::remark_connections(g);
    *genome_it = genome_to_json(g);
}

/// Version 2 -> 3: the network's time input T became a loop phase (fx::time_input); an older
/// effect keeps the seconds since its start, so it runs as it did.
void migrate_2_to_3(json& j, std::optional<uint64_t>) {
    j["format"]["version"] = 3;
    if (const auto settings = j.find("settings"); settings != j.end() && settings->is_object())
        (*settings)["time_mode"] = "since_start";
}

/// Migrations, the one place older files are brought up to date: kMigrations[v - 1] turns a
/// version-v object into a version v + 1 object (and sets format.version). When the format
/// changes: bump kEffectFormatVersion, append a migration, store a file under tests/io/data/v<N>/.
using Migration = void (*)(json&, std::optional<uint64_t> salt);
const std::array<Migration, kEffectFormatVersion - 1> kMigrations = {migrate_1_to_2, migrate_2_to_3};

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

evo::EffectAsset from_current(const json& j) {
    require_object(j, "", {"format", "class", "settings", "network", "genome", "lineage", "metadata"},
                   /*allow_x=*/true);
    fx::Effect e;
    const json& cls = required(j, "", "class");
    if (!cls.is_string()) fail("class", "expected a class name (generic, beam, plane, trail)");
    const auto c = fx::class_from_name(cls.get_ref<const std::string&>());
    if (!c) fail("class", "unknown class \"" + get_string(cls, "class", 64) + "\" (generic, beam, plane, trail)");
    e.cls = *c;
    e.settings = fx::default_settings(*c);
    settings_from_json(required(j, "", "settings"), e.settings);  // ranges: check_effect below

    const fx::NetworkLayout layout = fx::effect_layout(e);
    const json& net = required(j, "", "network");
    require_object(net, "network", {"inputs", "outputs"});
    const std::string what = std::string(fx::class_name(*c)) + " (with these settings' options)";
    check_names(required(net, "network", "inputs"), "network.inputs", layout.input_names(), what);
    check_names(required(net, "network", "outputs"), "network.outputs", layout.output_names(), what);

    try {
        e.genome = genome_from_json(required(j, "", "genome"), "genome", /*feed_forward=*/true);
    } catch (const GenomeJsonError& err) {
        throw EffectFileError(err.what());
    }
    for (size_t i = 0; i < e.genome.connections.size(); ++i) {
        const auto& gene = e.genome.connections[i];
        if (gene.innovation != neat::connection_innovation(gene.in, gene.out))
            fail("genome.connections[" + std::to_string(i) + "].innovation",
                 "is not the marking of its endpoints (neat::connection_innovation)");
    }
    evo::EffectAsset f;
    std::string err;
    auto checked = fx::CheckedEffect::check(std::move(e), &err);  // settings and layout, once
    if (!checked) throw EffectFileError(err);
    f.effect = std::move(*checked);
    if (j.contains("lineage")) f.lineage = lineage_from_json(j["lineage"]);
    if (j.contains("metadata")) f.metadata = metadata_from_json(j["metadata"]);
    return f;
}

/// Where a key goes in written text: the order of docs/file-format.md (header, the settings in
/// schema order, the genome's own order); unknown keys last.
int key_rank(const std::string& key) {
    static const std::vector<std::string> order = [] {
        std::vector<std::string> o = {"format", "name", "version", "class", "settings"};
        for (const fx::SettingField& f : fx::settings_schema()) {
            const std::string head(split_key(f.key).first);
            if (std::find(o.begin(), o.end(), head) == o.end()) o.push_back(head);
        }
        for (const char* k : {"x", "y", "z", "network", "inputs", "outputs", "genome",
                              "hidden_activation", "output_activation", "per_node_activation",
                              "nodes", "id", "kind", "activation", "connections", "innovation",
                              "in", "out", "weight", "enabled", "lineage", "parents", "generation",
                              "metadata", "author", "notes"})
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

json effect_to_json(const evo::EffectAsset& f) {
    const fx::Effect& e = f.effect.get();
    const fx::NetworkLayout layout = fx::effect_layout(e);
    return {{"format", {{"name", kFormatName}, {"version", kEffectFormatVersion}}},
            {"class", std::string(fx::class_name(e.cls))},
            {"settings", settings_to_json(e.settings)},
            {"network", {{"inputs", layout.input_names()}, {"outputs", layout.output_names()}}},
            {"genome", genome_to_json(e.genome)},
            {"lineage", {{"id", f.lineage.id}, {"parents", f.lineage.parents},
                         {"generation", f.lineage.generation}}},
            {"metadata", {{"name", f.metadata.name}, {"author", f.metadata.author},
                          {"notes", f.metadata.notes}}}};
}

evo::EffectAsset effect_from_json(const json& j, std::optional<uint64_t> legacy_salt) {
    if (!j.is_object()) fail("file", "expected a JSON object");
    const int version = format_version(j);
    if (version == kEffectFormatVersion) return from_current(j);
    json migrated = j;
    for (int v = version; v < kEffectFormatVersion; ++v)
        kMigrations[static_cast<size_t>(v - 1)](migrated, legacy_salt);
    return from_current(migrated);
}

std::string effect_to_text(const evo::EffectAsset& f) {
    return in_file_order(effect_to_json(f)).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

evo::EffectAsset effect_from_text(std::string_view text) {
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

evo::EffectAsset load_effect(const std::filesystem::path& path) {
    std::string text;
    if (std::string err = read_file_bounded(path, kMaxEffectFileBytes, "an effect file", text); !err.empty())
        throw EffectFileError(err);
    try {
        return effect_from_text(text);
    } catch (const EffectFileError& e) {
        throw EffectFileError(path.string() + ": " + e.what());
    }
}

void save_effect(const std::filesystem::path& path, const evo::EffectAsset& f) {
    if (std::string err = write_file_atomic(path, effect_to_text(f)); !err.empty())
        throw EffectFileError(err);
}


}  // namespace neatfx::io
