// The effect file, written as a spec: what it round-trips, what it refuses and how it says so.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "effect_test_util.h"
#include "io/effect_file.h"

namespace neatfx::io {
namespace {

using nlohmann::json;
using testing::json_error;
using testing::sample_effect;
using evo::new_effect_id;
using testing::text_error;
namespace fs = std::filesystem;

constexpr fx::EffectClass kClasses[] = {fx::EffectClass::Generic, fx::EffectClass::Beam,
                                        fx::EffectClass::Plane, fx::EffectClass::Trail};

/// A fresh empty folder under the system temp folder, removed at the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        std::string tmpl = (fs::temp_directory_path() / "neatfx_test_XXXXXX").string();
        path = ::mkdtemp(tmpl.data());
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path, fs::perms::owner_all, ec);
        fs::remove_all(path, ec);
    }
};

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Expects `error` to contain `part`.
#define EXPECT_ERROR_HAS(error, part) \
    EXPECT_NE((error).find(part), std::string::npos) << "error: " << (error)

TEST(EffectFile, RoundTripsEvolvedEffectsOfEveryClassExactly) {
    TempDir dir;
    for (const auto cls : kClasses) {
        for (uint64_t seed = 1; seed <= 5; ++seed) {
            evo::EffectAsset f = sample_effect(cls, seed * 31 + static_cast<uint64_t>(cls), 6, seed == 2);
            if (seed == 3) {
                fx::Effect e = f.effect.edit();
                e.settings.ttl_min = 0.123456789f;
                e.settings.texture = "fx/spark.png";
                f.effect = fx::CheckedEffect::check_or_throw(e);
            }
            ASSERT_EQ(fx::check_effect(f.effect.get()), "");
            EXPECT_GT(f.effect->genome.num_hidden(), 0) << "mutate more";
            const fs::path path = dir.path / "e.neatfx";
            save_effect(path, f);
            const evo::EffectAsset back = load_effect(path);
            EXPECT_EQ(effect_to_text(back), effect_to_text(f));
            EXPECT_EQ(read_all(path), effect_to_text(f));
            EXPECT_EQ(neat::genome_hash(back.effect->genome), neat::genome_hash(f.effect->genome));
            EXPECT_EQ(back.effect->settings.ttl_min, f.effect->settings.ttl_min);
            EXPECT_EQ(back.lineage.parents, f.lineage.parents);
            EXPECT_EQ(back.metadata.notes, f.metadata.notes);
        }
    }
}

TEST(EffectFile, TextIsPrettyStableAndEndsWithANewline) {
    const evo::EffectAsset f = sample_effect(fx::EffectClass::Beam, 7);
    const std::string text = effect_to_text(f);
    EXPECT_EQ(text, effect_to_text(effect_from_text(text)));
    EXPECT_EQ(text.back(), '\n');
    EXPECT_ERROR_HAS(text, "\n  \"class\": \"beam\"");
    EXPECT_ERROR_HAS(text, "\"ttl_min\": 1.5,");  // floats print as their short decimal
}

TEST(EffectFile, RejectsEveryPrefixOfAValidFile) {
    const std::string text = effect_to_text(sample_effect(fx::EffectClass::Plane, 3, 2));
    ASSERT_EQ(text_error(text), "");
    // Everything up to the final "}" is a truncation; the prefix with "}" but no newline is whole.
    const size_t last_brace = text.rfind('}');
    for (size_t n = 0; n < last_brace + 1; ++n)
        ASSERT_NE(text_error(std::string_view(text).substr(0, n)), "") << "prefix of " << n << " bytes loaded";
}

TEST(EffectFile, RejectsWrongTypesNamingTheField) {
    const json good = effect_to_json(sample_effect(fx::EffectClass::Generic, 4));
    ASSERT_EQ(json_error(good), "");
    struct Case { json::json_pointer field; json value; const char* error; };
    const std::vector<Case> cases = {
        {json::json_pointer("/format"), "neatfx.effect", "format: expected an object"},
        {json::json_pointer("/format/version"), "1", "format.version: expected an integer"},
        {json::json_pointer("/format/version"), 0, "format.version: expected a version"},
        {json::json_pointer("/format/name"), "neatfx.genome", "format.name"},
        {json::json_pointer("/class"), 3, "class: expected a class name"},
        {json::json_pointer("/class"), "smoke", "class: unknown class \"smoke\""},
        {json::json_pointer("/settings"), json::array(), "settings: expected an object"},
        {json::json_pointer("/settings/max_particles"), -1, "settings.max_particles: expected a non-negative integer"},
        {json::json_pointer("/settings/max_particles"), 2.5, "settings.max_particles: expected a non-negative integer"},
        {json::json_pointer("/settings/max_particles"), 0, "settings.max_particles: 0 is out of range"},
        {json::json_pointer("/settings/max_particles"), 5000000000ull, "settings.max_particles: 5000000000 is too large"},
        {json::json_pointer("/settings/emission_rate"), "fast", "settings.emission_rate: expected a number"},
        {json::json_pointer("/settings/emission_rate"), 1e300, "settings.emission_rate: out of range for a 32-bit float"},
        {json::json_pointer("/settings/ttl_min"), -1.0, "settings.ttl_min"},
        {json::json_pointer("/settings/ttl_max"), 0.5, "settings.ttl_max: must be at least ttl_min"},
        {json::json_pointer("/settings/shape"), "blob", "settings.shape: unknown shape \"blob\""},
        {json::json_pointer("/settings/shape"), 1, "settings.shape: expected a string"},
        {json::json_pointer("/settings/blend"), "multiply", "settings.blend: unknown blend \"multiply\" (additive, alpha)"},
        {json::json_pointer("/settings/shape_size"), json::array({1, 2, 3}), "settings.shape_size: expected an object"},
        {json::json_pointer("/settings/shape_size/y"), true, "settings.shape_size.y: expected a number"},
        {json::json_pointer("/settings/shape_size/w"), 1.0, "settings.shape_size.w: unknown field"},
        {json::json_pointer("/settings/input_age"), 1, "settings.input_age: expected true or false"},
        {json::json_pointer("/settings/texture"), json::object(), "settings.texture: expected a string"},
        {json::json_pointer("/settings/texture"), std::string(5000, 'a'), "settings.texture: longer than 4096 bytes"},
        {json::json_pointer("/settings/colour"), 1, "settings.colour: unknown field"},
        {json::json_pointer("/network/inputs"), "Px", "network.inputs: expected an array"},
        {json::json_pointer("/network/inputs/0"), 0, "network.inputs[0]: expected a name"},
        {json::json_pointer("/network/inputs/0"), "Qx", "network.inputs: does not match the generic"},
        {json::json_pointer("/network/outputs"), json::array({"Vx"}), "network.outputs: does not match"},
        {json::json_pointer("/genome/nodes/1/kind"), "sideways", "genome.nodes[1].kind"},
        {json::json_pointer("/genome/connections/2/weight"), "heavy", "genome.connections[2].weight: not a finite number"},
        {json::json_pointer("/genome/connections/2/enabled"), "yes", "genome.connections[2].enabled"},
        {json::json_pointer("/genome/connections/0/in"), -1, "genome.connections[0].in: expected an id of 16 hex digits"},
        {json::json_pointer("/genome/connections/0/in"), "12", "genome.connections[0].in: expected an id of 16"},
        {json::json_pointer("/genome/connections/0/innovation"), "0000000000000001", "genome.connections[0].innovation: is not the marking of its endpoints"},
        {json::json_pointer("/genome/hidden_activation"), "sinc", "genome.hidden_activation"},
        {json::json_pointer("/lineage"), "abc", "lineage: expected an object"},
        {json::json_pointer("/lineage/id"), 12, "lineage.id: expected a string"},
        {json::json_pointer("/lineage/id"), "a b", "lineage.id: ids may hold only"},
        {json::json_pointer("/lineage/parents"), "abc", "lineage.parents: expected an array"},
        {json::json_pointer("/lineage/parents/0"), 7, "lineage.parents[0]: expected a string"},
        {json::json_pointer("/lineage/generation"), -3, "lineage.generation: expected a non-negative integer"},
        {json::json_pointer("/metadata/name"), 5, "metadata.name: expected a string"},
        {json::json_pointer("/metadata/notes"), std::string(evo::kMaxMetadataBytes + 1, 'n'), "metadata.notes: longer than"},
        {json::json_pointer("/metadata/rating"), 5, "metadata.rating: unknown field"},
        {json::json_pointer("/genre"), "fire", "genre: unknown field"},
    };
    for (const Case& c : cases) {
        json j = good;
        j[c.field] = c.value;
        EXPECT_ERROR_HAS(json_error(j), c.error) << " for " << c.field.to_string() << " = " << c.value.dump().substr(0, 40);
    }
    EXPECT_ERROR_HAS(json_error(json::array()), "file: expected a JSON object");
    for (const char* key : {"format", "class", "settings", "network", "genome"}) {
        json j = good;
        j.erase(key);
        EXPECT_ERROR_HAS(json_error(j), std::string(key) + ": missing");
    }
}

TEST(EffectFile, RejectsNaNInfinityAndHugeWeights) {
    const std::string text = effect_to_text(sample_effect(fx::EffectClass::Trail, 5, 1));
    const json good = json::parse(text);
    const double w0 = good["genome"]["connections"][0]["weight"].get<double>();
    const std::string needle = "\"weight\": " + json(w0).dump();
    ASSERT_NE(text.find(needle), std::string::npos);
    for (const char* bad : {"\"NaN\"", "\"Infinity\"", "1e300", "-1e300", "1e7"}) {
        std::string t = text;
        t.replace(t.find(needle), needle.size(), std::string("\"weight\": ") + bad);
        const std::string err = text_error(t);
        EXPECT_ERROR_HAS(err, "genome.connections[0].weight: ") << " for " << bad;
    }
    EXPECT_ERROR_HAS(text_error(std::string(text).replace(text.find(needle), needle.size(), "\"weight\": \"NaN\"")),
                     "genome.connections[0].weight: not a finite number");
    // nlohmann refuses numbers beyond a double while parsing, before any field is known: the
    // error gives the line instead.
    const size_t line = 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<long>(text.find(needle)), '\n'));
    for (const char* bad : {"1e999", "-1e999"}) {
        std::string t = text;
        t.replace(t.find(needle), needle.size(), std::string("\"weight\": ") + bad);
        EXPECT_ERROR_HAS(text_error(t), "file: line " + std::to_string(line) + ": " + bad + " is not a finite number");
    }
    for (const char* bad : {"NaN", "nan", "Infinity", "inf"}) {  // not JSON at all
        std::string u = text;
        u.replace(u.find(needle), needle.size(), std::string("\"weight\": ") + bad);
        EXPECT_ERROR_HAS(text_error(u), "file: not valid JSON");
    }
}

TEST(EffectFile, RejectsDanglingConnectionEnds) {
    json j = effect_to_json(sample_effect(fx::EffectClass::Generic, 6));
    j["genome"]["connections"][3]["out"] = "000000000000270f";
    EXPECT_ERROR_HAS(json_error(j), "genome.connections[3].out: no node with id 000000000000270f");
    j = effect_to_json(sample_effect(fx::EffectClass::Generic, 6));
    j["genome"]["connections"][1]["in"] = "0000000000003039";
    EXPECT_ERROR_HAS(json_error(j), "genome.connections[1].in: no node with id 0000000000003039");
    j = effect_to_json(sample_effect(fx::EffectClass::Generic, 6));
    j["genome"]["connections"][0]["out"] = j["genome"]["nodes"][0]["id"];  // into an input
    EXPECT_ERROR_HAS(json_error(j), "genome.connections[0].out: a connection cannot feed an input");
}

TEST(EffectFile, RejectsDuplicateNodeIdsInnovationsAndConnections) {
    const json good = effect_to_json(sample_effect(fx::EffectClass::Beam, 8));
    json j = good;
    j["genome"]["nodes"][2]["id"] = j["genome"]["nodes"][1]["id"];
    EXPECT_ERROR_HAS(json_error(j), "genome.nodes[2].id: duplicate node id");
    j = good;
    j["genome"]["connections"][4]["innovation"] = j["genome"]["connections"][3]["innovation"];
    EXPECT_ERROR_HAS(json_error(j), "genome.connections[4].innovation: duplicate innovation");
    j = good;
    json copy = j["genome"]["connections"][0];
    copy["innovation"] = "00000000003d0900";
    j["genome"]["connections"].push_back(copy);
    EXPECT_ERROR_HAS(json_error(j), "duplicates another connection");
}

TEST(EffectFile, RejectsCyclesInAFeedForwardGenome) {
    // Find a hidden node h fed by some node; add h -> h (self-loop) and an output -> hidden loop.
    json j = effect_to_json(sample_effect(fx::EffectClass::Generic, 9));
    std::string hidden;
    for (const auto& n : j["genome"]["nodes"])
        if (n["kind"] == "hidden") hidden = n["id"].get<std::string>();
    ASSERT_FALSE(hidden.empty());
    json loop = {{"innovation", "00000000002dc6c0"}, {"in", hidden}, {"out", hidden}, {"weight", 0.5}, {"enabled", false}};
    j["genome"]["connections"].push_back(loop);
    EXPECT_ERROR_HAS(json_error(j), "genome.connections: the connections form a cycle");
}

TEST(EffectFile, RejectsAGenomeThatDoesNotFitTheClassLayout) {
    // A beam genome under a plane header: the names are right for plane but the genome is wider.
    json j = effect_to_json(sample_effect(fx::EffectClass::Beam, 10));
    const json plane = effect_to_json(sample_effect(fx::EffectClass::Plane, 10));
    j["class"] = "plane";
    j["network"] = plane["network"];
    EXPECT_ERROR_HAS(json_error(j), "genome: ");
    // Turning an option on changes the layout: the old names no longer match.
    j = effect_to_json(sample_effect(fx::EffectClass::Beam, 10));
    j["settings"]["input_time"] = true;
    EXPECT_ERROR_HAS(json_error(j), "network.inputs: does not match the beam");
}

TEST(EffectFile, RejectsANewerVersionNamingBothVersions) {
    json j = effect_to_json(sample_effect(fx::EffectClass::Generic, 11));
    j["format"]["version"] = kEffectFormatVersion + 1;
    j["shiny_new_field"] = 1;  // the version is refused before fields are looked at
    EXPECT_ERROR_HAS(json_error(j), "format.version: file is format version 4; this build reads up to 3");
}

TEST(EffectFile, RejectsAGigabyteFileBySizeWithoutReadingIt) {
    TempDir dir;
    const fs::path path = dir.path / "huge.neatfx";
    const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, off_t{1} << 30), 0);  // sparse: no disk, no memory
    ::close(fd);
    const auto start = std::chrono::steady_clock::now();
    try {
        (void)load_effect(path);
        FAIL() << "a 1 GB file loaded";
    } catch (const EffectFileError& e) {
        EXPECT_ERROR_HAS(std::string(e.what()), path.string() + ": 1073741824 bytes is larger than the limit");
    }
    // Refused by its size: far quicker than reading (or zero-filling) a gigabyte would be.
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(EffectFile, RejectsOversizedTextAndDeepNestingBeforeParsing) {
    const std::string big(kMaxEffectFileBytes + 1, ' ');
    EXPECT_ERROR_HAS(text_error(big), "file: 16777217 bytes is larger than the limit");
    std::string deep(100000, '[');
    EXPECT_ERROR_HAS(text_error(deep), "file: JSON nested deeper than");
    json j = effect_to_json(sample_effect(fx::EffectClass::Generic, 12));
    j["x-deep"] = json::parse(std::string(40, '[') + std::string(40, ']'));
    EXPECT_ERROR_HAS(text_error(j.dump()), "nested deeper");
}

TEST(EffectFile, MissingSettingsLineageAndMetadataTakeDefaults) {
    json j = effect_to_json(sample_effect(fx::EffectClass::Plane, 13));
    j["settings"] = {{"emission_rate", 12.5}, {"shape_size", {{"y", 2.0}}}};
    j.erase("lineage");
    j.erase("metadata");
    const evo::EffectAsset f = effect_from_json(j);
    const fx::EffectSettings d = fx::default_settings(fx::EffectClass::Plane);
    EXPECT_EQ(f.effect->settings.emission_rate, 12.5f);
    EXPECT_EQ(f.effect->settings.max_particles, d.max_particles);  // the plane default, 500
    EXPECT_EQ(f.effect->settings.shape_size.x, d.shape_size.x);
    EXPECT_EQ(f.effect->settings.shape_size.y, 2.0f);
    EXPECT_EQ(f.lineage.id, "");
    EXPECT_EQ(f.lineage.generation, 0u);
    EXPECT_EQ(f.metadata.name, "");
}

TEST(EffectFile, IgnoresTopLevelXKeysAndRefusesOtherUnknownKeys) {
    json j = effect_to_json(sample_effect(fx::EffectClass::Trail, 14));
    j["x-editor"] = {{"camera", {1, 2, 3}}};
    const evo::EffectAsset f = effect_from_json(j);
    EXPECT_EQ(effect_to_json(f).count("x-editor"), 0u);  // ignored, not written back
    j["settings"]["x-note"] = "hi";
    EXPECT_ERROR_HAS(json_error(j), "settings.x-note: unknown field");
}

TEST(EffectFile, LoadsEveryOlderVersion) {
    const fs::path data = fs::path(NEATFX_SOURCE_DIR) / "tests/io/data";
    for (int v = 1; v <= kEffectFormatVersion; ++v) {
        const fs::path dir = data / ("v" + std::to_string(v));
        int files = 0;
        ASSERT_TRUE(fs::is_directory(dir)) << "store a file of version " << v << " in " << dir;
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (entry.path().extension() != ".neatfx") continue;
            ++files;
            evo::EffectAsset f;
            EXPECT_NO_THROW(f = load_effect(entry.path())) << entry.path();
            EXPECT_EQ(fx::check_effect(f.effect.get()), "") << entry.path();
        }
        EXPECT_GE(files, 1) << "no stored file of version " << v;
    }
}

// Format 3 made the network's time T a loop phase (fx::time_input). Files of format 2 and older
// migrate to "since start", so an effect that reads T keeps running as it did
// (tests/render checks tests/io/data/v2/generic_time.neatfx against frames of the build before);
// new effects loop, and both modes and the period are kept by a save.
TEST(EffectFile, FilesBeforeTimeLoopedKeepTheSecondsSinceTheStart) {
    const fs::path data = fs::path(NEATFX_SOURCE_DIR) / "tests/io/data";
    int old_files = 0;
    for (const char* v : {"v1", "v2"}) {
        for (const auto& entry : fs::directory_iterator(data / v)) {
            if (entry.path().extension() != ".neatfx") continue;
            ++old_files;
            EXPECT_EQ(load_effect(entry.path()).effect->settings.time_mode, fx::TimeMode::SinceStart) << entry.path();
        }
    }
    EXPECT_GE(old_files, 10);
    const evo::EffectAsset timed = load_effect(data / "v2/generic_time.neatfx");
    EXPECT_TRUE(timed.effect->settings.input_time);
    EXPECT_EQ(effect_to_json(timed)["settings"]["time_mode"], "since_start");
    EXPECT_EQ(effect_from_json(effect_to_json(timed)).effect->settings.time_mode, fx::TimeMode::SinceStart);

    const evo::EffectAsset looping = load_effect(data / "v3/generic_time_loop.neatfx");
    EXPECT_EQ(looping.effect->settings.time_mode, fx::TimeMode::Loop);
    EXPECT_EQ(looping.effect->settings.loop_period, 3.0f);
    const json j = effect_to_json(looping);
    EXPECT_EQ(j["format"]["version"], 3);
    EXPECT_EQ(j["settings"]["time_mode"], "loop");
    EXPECT_EQ(j["settings"]["loop_period"], 3.0);

    const evo::EffectAsset fresh = sample_effect(fx::EffectClass::Generic, 19);
    EXPECT_EQ(fresh.effect->settings.time_mode, fx::TimeMode::Loop);
    json bad = effect_to_json(fresh);
    bad["settings"]["time_mode"] = "forever";
    EXPECT_ERROR_HAS(json_error(bad), "settings.time_mode: unknown time_mode \"forever\" (loop, since_start)");
    bad["settings"]["time_mode"] = "loop";
    bad["settings"]["loop_period"] = 0.0;
    EXPECT_ERROR_HAS(json_error(bad), "settings.loop_period: 0 is out of range");
}

TEST(EffectFile, AtomicSaveLeavesTheOldFileIntactWhenTheWriteFails) {
    TempDir dir;
    const fs::path path = dir.path / "keep.neatfx";
    const evo::EffectAsset old_file = sample_effect(fx::EffectClass::Generic, 15);
    save_effect(path, old_file);
    const std::string before = read_all(path);
    const evo::EffectAsset next = sample_effect(fx::EffectClass::Beam, 16);

    // The target is a folder: refused, naming it.
    fs::create_directory(dir.path / "folder.neatfx");
    try {
        save_effect(dir.path / "folder.neatfx", next);
        FAIL() << "saved over a folder";
    } catch (const EffectFileError& e) {
        EXPECT_ERROR_HAS(std::string(e.what()), (dir.path / "folder.neatfx").string());
    }
    // The folder does not exist.
    EXPECT_THROW(save_effect(dir.path / "missing" / "x.neatfx", next), EffectFileError);
    // The folder is not writable (root ignores permissions, so only checked for other users).
    if (::geteuid() != 0) {
        fs::permissions(dir.path, fs::perms::owner_read | fs::perms::owner_exec);
        try {
            save_effect(path, next);
            FAIL() << "saved into a read-only folder";
        } catch (const EffectFileError& e) {
            EXPECT_ERROR_HAS(std::string(e.what()), path.string());
        }
        fs::permissions(dir.path, fs::perms::owner_all);
    }
    EXPECT_EQ(read_all(path), before);
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++entries;
    EXPECT_EQ(entries, 2) << "a temporary file was left behind";  // keep.neatfx, folder.neatfx
    save_effect(path, next);  // and a good save replaces it
    EXPECT_EQ(read_all(path), effect_to_text(next));
}

TEST(EffectFile, LoadErrorsNameTheFile) {
    TempDir dir;
    const fs::path path = dir.path / "bad.neatfx";
    std::ofstream(path) << "{\"format\": {\"name\": \"neatfx.effect\", \"version\": 1}}";
    try {
        (void)load_effect(path);
        FAIL();
    } catch (const EffectFileError& e) {
        EXPECT_EQ(std::string(e.what()), path.string() + ": class: missing");
    }
    EXPECT_THROW((void)load_effect(dir.path / "none.neatfx"), EffectFileError);
    EXPECT_THROW((void)load_effect(dir.path), EffectFileError);
}

TEST(EffectFile, TheExampleInTheFormatDocumentLoads) {
    const std::string doc = read_all(fs::path(NEATFX_SOURCE_DIR) / "docs/file-format.md");
    const size_t start = doc.find("```json\n");
    ASSERT_NE(start, std::string::npos) << "docs/file-format.md has no ```json example";
    const size_t end = doc.find("```", start + 8);
    ASSERT_NE(end, std::string::npos);
    const evo::EffectAsset f = effect_from_text(std::string_view(doc).substr(start + 8, end - start - 8));
    EXPECT_EQ(f.effect->cls, fx::EffectClass::Plane);
    EXPECT_EQ(f.metadata.name, "rising embers");
}

TEST(EffectFile, NewIdsAreSixteenHexDigitsAndDiffer) {
    Rng rng(1);
    const std::string a = new_effect_id(rng), b = new_effect_id(rng);
    EXPECT_EQ(a.size(), 16u);
    EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_NE(a, b);
}

}  // namespace
}  // namespace neatfx::io
