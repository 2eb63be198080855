// The session file (iec/session_file.h): exact round trips, determinism across save and load,
// strict refusal of bad files with the field named, and the fuzzer's seed corpus.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "iec/session_file.h"
#include "io/effect_file.h"
#include "neat/markings.h"
#include "session_test_util.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::iec {
namespace {

using testing::read_text;

using nlohmann::json;

void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

/// The error message session_from_json gives for `j`, or "" if it loads.
std::string error_of(const json& j) {
    try {
        (void)session_from_json(j);
    } catch (const SessionFileError& e) {
        return e.what();
    }
    return "";
}

std::string error_of_text(const std::string& text) {
    try {
        (void)session_from_text(text);
    } catch (const SessionFileError& e) {
        return e.what();
    }
    return "";
}

/// A session that went through every kind of action, the last generation all split.
Session scripted_session(uint64_t seed) {
    Session s(seed);
    testing::run_script(s);
    EvolutionSettings e = s.evolution();
    e.refine = false;
    e.mutation.add_node_prob = 1.0;
    e.mutation.allowed_activations = {neat::Activation::Sine, neat::Activation::Tanh};
    s.set_evolution(e);
    s.new_generation();  // from the selected slot 2: every offspring has a new hidden node
    s.select(1);
    return s;
}

/// The next steps both copies of a session take in the determinism test.
void continue_evolution(Session& s) {
    s.select(4);
    s.toggle_select(7);
    s.new_generation();
    s.select(0);
    s.new_generation();
    s.reset();
    s.select(3);
    s.new_generation();
}

TEST(SessionFile, SaveThenLoadGivesTheSameStateAndReSavingTheSameBytes) {
    const auto dir = testing::temp_dir("roundtrip");
    const Session s = scripted_session(30);
    save_session(dir / "a.session", s);
    const Session loaded = load_session(dir / "a.session");
    EXPECT_FALSE(loaded.dirty());
    EXPECT_EQ(loaded.current(), s.current());
    EXPECT_EQ(loaded.generation_count(), s.generation_count());
    EXPECT_EQ(loaded.can_undo(), s.can_undo());
    EXPECT_EQ(loaded.can_redo(), s.can_redo());
    EXPECT_EQ(loaded.state().undo, s.state().undo);
    EXPECT_EQ(loaded.state().redo, s.state().redo);
    for (int g = 0; g < s.generation_count(); ++g) EXPECT_EQ(loaded.generation(g).candidates, s.generation(g).candidates);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(loaded.state().rng.s[i], s.state().rng.s[i]);
    EXPECT_EQ(std::vector<int>(loaded.selection().begin(), loaded.selection().end()), std::vector<int>{1});
    EXPECT_EQ(loaded.evolution().mutation.allowed_activations, s.evolution().mutation.allowed_activations);
    save_session(dir / "b.session", loaded);
    EXPECT_EQ(read_text(dir / "a.session"), read_text(dir / "b.session"));
    std::filesystem::remove_all(dir);
}

TEST(SessionFile, ContinuingFromTheSavedAndTheLiveSessionGivesTheSameGenerations) {
    Session live = scripted_session(31);
    Session loaded = session_from_text(session_to_text(live));
    continue_evolution(live);
    continue_evolution(loaded);
    EXPECT_EQ(session_to_text(live), session_to_text(loaded));
    EXPECT_EQ(io::effect_to_json(live.candidate(6)), io::effect_to_json(loaded.candidate(6)));
}

// --- SessionTextCache: the autosave's incremental text ------------------------------------------

/// The particle size saved for generation `g`'s first candidate, read back from `text`.
double saved_particle_size(const std::string& text, size_t g) {
    return json::parse(text)["generations"][g]["candidates"][0]["settings"]["particle_size"].get<double>();
}

TEST(SessionFile, CachedTextIsTheSameBytesAsTheWholeTextAfterEveryKindOfAction) {
    Session s(40);
    SessionTextCache cache;
    int step = 0;
    auto check = [&] {
        ++step;
        EXPECT_EQ(cache.text(s), session_to_text(s)) << "after step " << step;
    };
    check();
    s.select(3);
    check();
    s.new_generation();
    check();
    s.select(0);
    s.toggle_select(5);
    s.new_generation();  // crossover
    check();
    fx::EffectSettings st = s.settings();
    st.particle_size = 0.7f;
    ASSERT_EQ(s.set_settings(st), "");  // edits the current generation's candidates
    check();
    ASSERT_EQ(s.go_to(0), "");
    st.ttl_max = 4.0f;
    ASSERT_EQ(s.set_settings(st), "");  // edits generation 0, no longer current afterwards
    check();
    ASSERT_EQ(s.go_to(2), "");
    check();
    s.undo();
    check();
    s.redo();
    check();
    ASSERT_EQ(s.set_class(fx::EffectClass::Trail), "");
    s.reset();
    check();
    ASSERT_EQ(s.load_effect_as_seed(testing::one_connection_effect(fx::EffectClass::Generic, 9)), "");
    check();
    // Another session through the same cache: nothing of the first may leak into its text.
    s = scripted_session(41);
    check();
    s = Session(42);
    check();
}

TEST(SessionFile, CachedTextReusesTheGenerationsThatDidNotChangeAndRedoesTheCurrentOne) {
    Session s(43);
    for (int g = 0; g < 4; ++g) {
        s.select(g);
        s.new_generation();
    }
    ASSERT_EQ(s.generation_count(), 5);
    SessionTextCache cache;
    (void)cache.text(s);
    EXPECT_EQ(cache.reused(), 0u);
    s.select(2);  // a click: only the selection changed
    EXPECT_EQ(cache.text(s), session_to_text(s));
    EXPECT_EQ(cache.reused(), 4u);  // all but the current one

    // An edit is a new generation: every earlier one is reused, and the new one is written.
    ASSERT_EQ(s.go_to(1), "");
    fx::EffectSettings st = s.candidate(0).effect->settings;
    st.particle_size = 2.5f;
    const int first[] = {0};
    ASSERT_EQ(s.edit_candidates(first, st, "size"), "");
    ASSERT_EQ(s.generation_count(), 6);
    std::string text = cache.text(s);
    EXPECT_EQ(cache.reused(), 5u);
    EXPECT_DOUBLE_EQ(saved_particle_size(text, 5), 2.5);
    EXPECT_EQ(static_cast<float>(saved_particle_size(text, 1)), s.generation(1).candidates[0].effect->settings.particle_size);
    EXPECT_EQ(text, session_to_text(s));
    // An edit that changes nothing adds nothing.
    ASSERT_EQ(s.edit_candidates(first, st, "size"), "");
    EXPECT_EQ(s.generation_count(), 6);
}

TEST(SessionFile, SavingThroughACacheWritesTheWholeText) {
    const auto dir = testing::temp_dir("cached_save");
    Session s = scripted_session(44);
    SessionTextCache cache;
    save_session(dir / "a.session", s, cache);
    s.select(5);
    save_session(dir / "a.session", s, cache);
    EXPECT_EQ(read_text(dir / "a.session"), session_to_text(s));
    std::filesystem::remove_all(dir);
}

TEST(SessionFile, TheTextNamesItsFormatAndIsOneLine) {
    const std::string text = session_to_text(Session(32));
    const json j = json::parse(text);
    EXPECT_EQ(j["format"]["name"], "neatfx.session");
    EXPECT_EQ(j["format"]["version"], kSessionFormatVersion);
    EXPECT_EQ(j["generations"].size(), 1u);
    EXPECT_EQ(j["generations"][0]["candidates"].size(), 9u);
    EXPECT_EQ(text.find('\n'), text.size() - 1);
}

TEST(SessionFile, TruncatedTextIsRefused) {
    const std::string text = session_to_text(scripted_session(33));
    for (const size_t cut : {size_t{0}, size_t{1}, text.size() / 3, text.size() - 3}) {
        const std::string err = error_of_text(text.substr(0, cut));
        EXPECT_EQ(err.rfind("file: not valid JSON", 0), 0u) << cut << ": " << err;
    }
}

TEST(SessionFile, ANewerVersionAndAnotherKindOfFileAreRefused) {
    json j = session_to_json(Session(34));
    json newer = j;
    newer["format"]["version"] = kSessionFormatVersion + 1;
    EXPECT_EQ(error_of(newer).rfind("format.version: file is format version " + std::to_string(kSessionFormatVersion + 1), 0), 0u)
        << error_of(newer);
    json effect = io::effect_to_json(Session(34).candidate(0));
    EXPECT_EQ(error_of(effect).rfind("format.name: expected \"neatfx.session\"", 0), 0u) << error_of(effect);
    EXPECT_EQ(error_of(json::array()), "file: expected a JSON object");
    EXPECT_EQ(error_of_text("\"neatfx.session\""), "file: expected a JSON object");
}

TEST(SessionFile, BadFieldsAreRefusedWithTheFieldNamed) {
    const json good = session_to_json(scripted_session(35));
    ASSERT_EQ(error_of(good), "");
    struct Case {
        const char* expect;  // the message begins with this
        void (*edit)(json&);
    };
    const Case cases[] = {
        {"class: unknown class \"smoke\"", [](json& j) { j["class"] = "smoke"; }},
        {"settings.ttl_min: ", [](json& j) { j["settings"]["ttl_min"] = -3; }},
        {"settings.colour: unknown field", [](json& j) { j["settings"]["colour"] = 1; }},
        {"evolution.add_node_prob: missing", [](json& j) { j["evolution"].erase("add_node_prob"); }},
        {"evolution.strength: expected a number", [](json& j) { j["evolution"]["strength"] = "x"; }},
        {"evolution.weight_perturb_prob: must be a probability", [](json& j) { j["evolution"]["weight_perturb_prob"] = 1.5; }},
        {"evolution.allowed_activations[0]: unknown activation", [](json& j) { j["evolution"]["allowed_activations"] = {"warp"}; }},
        {"evolution.output_activation_prob: missing", [](json& j) { j["evolution"].erase("output_activation_prob"); }},
        {"evolution.output_activation_prob: must be a probability", [](json& j) { j["evolution"]["output_activation_prob"] = 2; }},
        {"history: unknown field", [](json& j) { j["history"] = json::object(); }},  // gone in version 2
        {"rng[2]: expected 16", [](json& j) { j["rng"][2] = "12"; }},
        {"rng: the all-zero state", [](json& j) { j["rng"] = {"0000000000000000", "0000000000000000", "0000000000000000", "0000000000000000"}; }},
        {"generations: a session holds at least one", [](json& j) { j["generations"] = json::array(); }},
        {"generations[0].candidates: expected an array of 9", [](json& j) { j["generations"][0]["candidates"].erase(0); }},
        {"generations[1].candidates[3]: genome.connections[0].weight", [](json& j) { j["generations"][1]["candidates"][3]["genome"]["connections"][0]["weight"] = "heavy"; }},
        {"generations[1].candidates[3]: network.inputs", [](json& j) { j["generations"][1]["candidates"][3]["class"] = "plane"; }},
        {"generations[1].candidates[3]: class differs from candidates[0]", [](json& j) { j["generations"][1]["candidates"][3]["class"] = "trail"; }},
        {"generations[2].parent: 5 is not -1 or an earlier", [](json& j) { j["generations"][2]["parent"] = 5; }},
        {"generations[1].parent: offspring and edits have a parent", [](json& j) { j["generations"][1]["parent"] = -1; }},
        {"generations[1].origin: expected random", [](json& j) { j["generations"][1]["origin"] = "magic"; }},
        {"generations[1].selection[0]: expected an integer in [0, 8]", [](json& j) { j["generations"][1]["selection"] = {9}; }},
        {"generations[1].selection[1]: slot 2 twice", [](json& j) { j["generations"][1]["selection"] = {2, 2}; }},
        {"generations[0].colour: unknown field", [](json& j) { j["generations"][0]["colour"] = 1; }},
        {"generations[0].pins: missing", [](json& j) { j["generations"][0].erase("pins"); }},
        {"generations[1].pins[0].key: unknown setting \"colour\"", [](json& j) { j["generations"][1]["pins"] = {{{"key", "colour"}, {"value", 1}}}; }},
        {"generations[1].pins[0].value: unknown velocity_frame \"spiral\"", [](json& j) { j["generations"][1]["pins"] = {{{"key", "velocity_frame"}, {"value", "spiral"}}}; }},
        {"generations[1].pins[0]: blend is the same for all nine", [](json& j) { j["generations"][1]["pins"] = {{{"key", "blend"}, {"value", "alpha"}}}; }},
        {"generations[1].pins[0].value: expected", [](json& j) { j["generations"][1]["pins"] = {{{"key", "input_age"}, {"value", 1}}}; }},
        {"current: expected an integer in [0, ", [](json& j) { j["current"] = 99; }},
        {"undo[0]: expected an integer", [](json& j) { j["undo"] = {-4}; }},
        {"redo: expected an array", [](json& j) { j["redo"] = 3; }},
        {"lineage: unknown field", [](json& j) { j["lineage"] = 1; }},
        {"format: missing", [](json& j) { j.erase("format"); }},
    };
    for (const Case& c : cases) {
        json j = good;
        c.edit(j);
        const std::string err = error_of(j);
        EXPECT_EQ(err.rfind(c.expect, 0), 0u) << "expected \"" << c.expect << "\", got \"" << err << "\"";
    }
    json x = good;
    x["x-editor"] = {{"window", 3}};  // top-level x- keys are ignored
    EXPECT_EQ(error_of(x), "");
}

TEST(SessionFile, DeepNestingAndMissingOrOddPathsAreRefused) {
    EXPECT_EQ(error_of_text(std::string(100000, '[')), "file: JSON nested deeper than 32 levels");
    const auto dir = testing::temp_dir("paths");
    try {
        (void)load_session(dir / "none.session");
        ADD_FAILURE();
    } catch (const SessionFileError& e) {
        EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
    }
    EXPECT_THROW((void)load_session(dir), SessionFileError);
    write_text(dir / "bad.session", "{\"format\": {\"name\": \"neatfx.session\", \"version\": 1}");
    try {
        (void)load_session(dir / "bad.session");
        ADD_FAILURE();
    } catch (const SessionFileError& e) {
        EXPECT_EQ(std::string(e.what()).rfind((dir / "bad.session").string() + ": file: not valid JSON", 0), 0u);
    }
    EXPECT_THROW(save_session(dir / "no" / "such" / "x.session", Session(1)), SessionFileError);
    std::filesystem::remove_all(dir);
}

TEST(SessionFile, AnOddSourceNameIsCleanedSoTheSessionStillSavesAndLoads) {
    Session s(37);
    const evo::EffectAsset f = s.candidate(3);
    ASSERT_EQ(s.load_effect_as_seed(f, "bad\xff\xfe\tname \xc3\xa9" + std::string(5000, 'x')), "");
    const std::string label = s.label(1);
    EXPECT_EQ(label.rfind("Gen 1 (opened bad???name \xc3\xa9xxx", 0), 0u) << label;
    EXPECT_LE(s.generation(1).source.size(), kMaxSourceBytes);
    const std::string text = session_to_text(s);
    EXPECT_EQ(session_to_text(session_from_text(text)), text);
}

TEST(SessionFile, RestoreRefusesAnInconsistentStateAndKeepsTheOldOne) {
    Session s(36);
    SessionState st = scripted_session(36).state();
    st.generations[1].bred_from.clear();
    EXPECT_EQ(s.restore(st), "generations[1].bred_from: empty");
    st = scripted_session(36).state();
    Rng rng(1);
    st.generations[2].candidates[4].effect = neatfx::fixtures::minimal_effect(fx::EffectClass::Plane, rng);
    EXPECT_EQ(s.restore(st), "generations[2].candidates[4]: class differs from candidates[0]");
    EXPECT_EQ(s.generation_count(), 1);
    EXPECT_EQ(s.restore(scripted_session(36).state()), "");
    EXPECT_EQ(s.generation_count(), scripted_session(36).generation_count());
}

/// The fuzzer's seed corpus (fuzz/corpus/session_file/): two small sessions. Run with
/// NEATFX_WRITE_SESSION_CORPUS=DIR to (re)write them there.
TEST(SessionFile, SeedCorpusSessionsRoundTripAndTheCommittedOnesLoad) {
    Session fresh(40, fx::EffectClass::Generic);
    fresh.select(4);
    Session plane(41, fx::EffectClass::Plane);
    plane.select(2);
    plane.toggle_select(5);
    plane.new_generation();
    plane.undo();
    for (const Session* s : {&fresh, &plane}) {
        const std::string text = session_to_text(*s);
        EXPECT_LT(text.size(), 131072u);  // the fuzzer's -max_len
        EXPECT_EQ(session_to_text(session_from_text(text)), text);
    }
    if (const char* out = std::getenv("NEATFX_WRITE_SESSION_CORPUS")) {
        write_text(std::filesystem::path(out) / "generic_fresh.session", session_to_text(fresh));
        write_text(std::filesystem::path(out) / "plane_crossed.session", session_to_text(plane));
    }
    const std::filesystem::path corpus = std::filesystem::path(NEATFX_SOURCE_DIR) / "fuzz/corpus/session_file";
    for (const char* name : {"generic_fresh.session", "plane_crossed.session"}) {
        ASSERT_TRUE(std::filesystem::exists(corpus / name)) << name;
        EXPECT_NO_THROW((void)load_session(corpus / name)) << name;
    }
}

TEST(SessionFile, VersionOneSessionsLoadWithTheirCandidatesAndAlignedHiddenNodes) {
    // Stored by the build before content-derived markings: an innovation history, counter-
    // numbered nodes. Loading drops the history; each effect keeps its settings and genome
    // structure, and a hidden node two candidates shared keeps one (new) id in both.
    const std::filesystem::path dir = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/iec/data/v1";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".session") continue;
        ++files;
        const json old = json::parse(read_text(entry.path()));
        ASSERT_EQ(old["format"]["version"], 1);
        const Session s = load_session(entry.path());
        ASSERT_EQ(s.generation_count(), static_cast<int>(old["generations"].size()));
        std::map<uint64_t, neat::NodeId> renamed;  // old hidden id -> new id, across the session
        for (int g = 0; g < s.generation_count(); ++g)
            for (int k = 0; k < kCandidates; ++k) {
                const json& was = old["generations"][static_cast<size_t>(g)]["candidates"][static_cast<size_t>(k)];
                const fx::Effect& now = s.generation(g).candidates[static_cast<size_t>(k)].effect.get();
                EXPECT_EQ(io::settings_to_json(now.settings), io::effect_to_json(io::effect_from_json(was))["settings"]);
                EXPECT_EQ(now.genome.connections.size(), was["genome"]["connections"].size());
                std::vector<neat::NodeId> hidden;
                for (const auto& n : now.genome.nodes)
                    if (n.kind == neat::NodeKind::Hidden) hidden.push_back(n.id);
                std::vector<uint64_t> old_hidden;
                for (const auto& n : was["genome"]["nodes"])
                    if (n["kind"] == "hidden") old_hidden.push_back(n["id"].get<uint64_t>());
                ASSERT_EQ(hidden.size(), old_hidden.size());
                for (uint64_t id : old_hidden) {
                    const neat::NodeId want = neat::legacy_node_id(neat::text_hash(old["rng"].dump()), id);
                    EXPECT_GE(now.genome.node_index(want), 0);
                    const auto [it, fresh] = renamed.try_emplace(id, want);
                    EXPECT_EQ(it->second, want);
                }
            }
        const std::string text = session_to_text(s);
        EXPECT_EQ(json::parse(text)["format"]["version"], kSessionFormatVersion);
        EXPECT_EQ(json::parse(text).count("history"), 0u);
        EXPECT_EQ(session_to_text(session_from_text(text)), text);
    }
    EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace neatfx::iec
