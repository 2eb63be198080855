/// The editor's pure parts: designer words, the panel's commits, preferences and frame times.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "app/frame_rate.h"
#include "app/preferences.h"
#include "app/probe.h"
#include "app/settings_edit.h"
#include "app/words.h"
#include "fx/layout.h"
#include "fx/settings_schema.h"

namespace neatfx::app {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("neatfx_app_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

TEST(DesignerWords, InputsReadAsWordsWithPositionTogether) {
    fx::NetworkLayout l;
    l.inputs = {fx::Input::Px, fx::Input::Py, fx::Input::Pz, fx::Input::Dc, fx::Input::Age};
    EXPECT_EQ(inputs_phrase(l), "position, distance from centre, age");
    l.inputs = {fx::Input::Px, fx::Input::Pz, fx::Input::Dc};
    EXPECT_EQ(inputs_phrase(l), "position X, position Z, distance from centre");
}

TEST(DesignerWords, PortsReadAsWordsAndOtherNamesStay) {
    EXPECT_EQ(port_words("Dc"), std::string(fx::input_info(fx::Input::Dc).label));
    EXPECT_EQ(port_words("Vx"), std::string(fx::output_info(fx::Output::Vx).label));
    EXPECT_NE(port_words("Dc"), "Dc");
    EXPECT_EQ(port_words("bias"), "bias");
    EXPECT_EQ(port_by_name("h12"), nullptr);
}

TEST(DesignerWords, StrengthReadsAsSmallMediumOrLargeChange) {
    EXPECT_EQ(change_words(0.0), "no change");
    EXPECT_EQ(change_words(kSmallChange), "small change");
    EXPECT_EQ(change_words(kMediumChange), "medium change");
    EXPECT_EQ(change_words(kLargeChange), "large change");
    EXPECT_EQ(change_words(4.0), "large change");
}

TEST(DesignerWords, FitTextCutsWholeCharactersAndEndsInDots) {
    const auto width = [](const std::string& s) { return float(s.size()); };
    EXPECT_EQ(fit_text("short", 10, width), "short");
    EXPECT_EQ(fit_text("sees position, age", 10, width), "sees po...");
    EXPECT_EQ(fit_text("caf\xc3\xa9 au lait", 7, width), "caf...");
}

TEST(SettingsEdit, InvalidMinAboveMaxIsMadeValidAndExplainedInWords) {
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    s.ttl_min = 4.0;
    s.ttl_max = 2.0;
    const std::string why = make_valid(s, fx::EffectClass::Generic);
    EXPECT_TRUE(fx::validate_settings(s).empty());
    EXPECT_GE(s.ttl_max, s.ttl_min);
    const std::string min_label(fx::find_setting("ttl_min")->label), max_label(fx::find_setting("ttl_max")->label);
    EXPECT_NE(why.find(max_label + " is now"), std::string::npos) << why;
    EXPECT_NE(why.find("must be at least " + min_label), std::string::npos) << why;
    EXPECT_EQ(why.find("ttl_"), std::string::npos) << why;
    fx::EffectSettings ok = fx::default_settings(fx::EffectClass::Generic);
    EXPECT_EQ(make_valid(ok, fx::EffectClass::Generic), "");
}

TEST(SettingsEdit, ChangedFieldsAreTakenOverAndTheRestKept) {
    const fx::EffectSettings a = fx::default_settings(fx::EffectClass::Generic);
    fx::EffectSettings b = a;
    b.ttl_max = a.ttl_max + 1.0;
    const auto fields = changed_fields(a, b, fx::EffectClass::Generic, /*genes=*/true);
    ASSERT_EQ(fields.size(), 1u);
    EXPECT_EQ(fields[0]->key, "ttl_max");
    fx::EffectSettings other = a;
    other.ttl_min = 0.5;
    const fx::EffectSettings merged = with_fields(other, b, fields);
    EXPECT_EQ(merged.ttl_max, b.ttl_max);
    EXPECT_EQ(merged.ttl_min, 0.5);
}

TEST(Preferences, MissingFileGivesDefaultsWithTheGridOn) {
    const fs::path d = temp_dir("missing");
    std::string warning;
    const Preferences p = load_preferences(d / "neatfx" / "preferences.json", &warning);
    EXPECT_EQ(p, Preferences{});
    EXPECT_TRUE(p.ground_grid);
    EXPECT_EQ(warning, "");
    fs::remove_all(d);
}

TEST(Preferences, SavedAndLoadedBackWithTheTokenInMode0600) {
    const fs::path d = temp_dir("round");
    const fs::path path = d / "neatfx" / "preferences.json";
    Preferences p;
    p.ground_grid = false;
    p.glow = 2.5f;
    p.background = {0.25f, 0.5f, 0.75f, 1.0f};
    p.shared_camera = true;
    p.hint_done = true;
    remember_folder(p, "/tmp/a");
    remember_folder(p, "/tmp/b");
    remember_folder(p, "/tmp/a");
    EXPECT_EQ(p.recent_folders, (std::vector<std::string>{"/tmp/a", "/tmp/b"}));
    remember_file(p, "/tmp/c/fire.neatfx");
    remember_file(p, "/tmp/a/smoke.neatfx");
    remember_file(p, "/tmp/c/fire.neatfx");
    EXPECT_EQ(p.recent_files, (std::vector<std::string>{"/tmp/c/fire.neatfx", "/tmp/a/smoke.neatfx"}));
    EXPECT_EQ(p.recent_folders, (std::vector<std::string>{"/tmp/c", "/tmp/a", "/tmp/b"}));
    EXPECT_EQ(p.last_folder, "/tmp/c");
    for (int i = 0; i < 20; ++i) remember_file(p, "/tmp/f" + std::to_string(i) + ".neatfx");
    EXPECT_EQ(p.recent_files.size(), kMaxRecentFiles);
    EXPECT_EQ(p.recent_files.front(), "/tmp/f19.neatfx");
    p.gallery_server = "http://127.0.0.1:8080";
    p.gallery_token = std::string(64, 'a') + "\"\\";  // JSON-escaped characters survive too
    // A file left readable by others (an older editor wrote 0644) becomes 0600: it holds the token.
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "{}";
    ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
    const mode_t old = ::umask(022);
    const std::string err = save_preferences(path, p);
    ::umask(old);
    ASSERT_EQ(err, "");
    struct stat st{};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    std::string warning;
    const Preferences back = load_preferences(path, &warning);
    EXPECT_EQ(back, p);
    EXPECT_EQ(back.gallery_token, p.gallery_token);
    EXPECT_EQ(back.gallery_server, "http://127.0.0.1:8080");
    EXPECT_EQ(warning, "");
    // A token too long for a preferences file is refused by name, and the rest still loads.
    std::ofstream(path) << R"({"glow": 2.5, "gallery_token": ")" << std::string(kMaxGalleryField + 1, 'b') << R"("})";
    const Preferences bad = load_preferences(path, &warning);
    EXPECT_EQ(bad.gallery_token, "");
    EXPECT_EQ(bad.glow, 2.5f);
    EXPECT_NE(warning.find("\"gallery_token\" is not valid"), std::string::npos) << warning;
    fs::remove_all(d);
}

TEST(Preferences, ABadFileNamesTheProblemAndGivesDefaults) {
    const fs::path d = temp_dir("bad");
    const fs::path path = d / "preferences.json";
    std::ofstream(path) << "{ not json";
    std::string warning;
    EXPECT_EQ(load_preferences(path, &warning), Preferences{});
    EXPECT_NE(warning.find(path.string()), std::string::npos) << warning;
    EXPECT_NE(warning.find("defaults"), std::string::npos) << warning;

    std::ofstream(path, std::ios::trunc) << R"({"ground_grid": false, "glow": "bright"})";
    warning.clear();
    const Preferences p = load_preferences(path, &warning);
    EXPECT_FALSE(p.ground_grid);              // the good field is kept
    EXPECT_EQ(p.glow, Preferences{}.glow);    // the bad one is the default
    EXPECT_NE(warning.find("glow"), std::string::npos) << warning;
    fs::remove_all(d);
}

TEST(Preferences, PathFollowsXdgConfigHome) {
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old != nullptr ? old : "";
    ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(preferences_path(), fs::path("/tmp/xdg-test/neatfx/preferences.json"));
    if (old != nullptr) ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
    else ::unsetenv("XDG_CONFIG_HOME");
}

TEST(Preferences, TypedPathsAreFullAndStartInTheLastFolder) {
    EXPECT_EQ(full_path("fire.neatfx", "/data/effects"), fs::path("/data/effects/fire.neatfx"));
    EXPECT_EQ(full_path("sub/../fire.gif", "/data/effects"), fs::path("/data/effects/fire.gif"));
    EXPECT_EQ(full_path("/abs/fire.neatfx", "/data/effects"), fs::path("/abs/fire.neatfx"));
    EXPECT_EQ(full_path("", "/data/effects"), fs::path());
    EXPECT_EQ(effect_file_path("campfire", "/data/effects"), fs::path("/data/effects/campfire.neatfx"));
    EXPECT_EQ(effect_file_path("fire.neatfx", "/data/effects"), fs::path("/data/effects/fire.neatfx"));
    EXPECT_EQ(effect_file_path("fire.v2", "/data/effects"), fs::path("/data/effects/fire.v2.neatfx"));
    EXPECT_EQ(effect_file_path("fx/", "/data/effects"), fs::path("/data/effects/fx/"));
    EXPECT_EQ(effect_file_path("", "/data/effects"), fs::path());
    if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') {
        EXPECT_EQ(full_path("~/fx/a.neatfx", "/data"), (fs::path(home) / "fx/a.neatfx").lexically_normal());
    }
    const fs::path d = temp_dir("folders");
    Preferences p;
    EXPECT_EQ(start_folder(p, "/fallback"), fs::path("/fallback"));
    remember_folder(p, d.string());
    EXPECT_EQ(start_folder(p, "/fallback"), d);
    fs::remove_all(d);  // a folder that is gone is not offered
    EXPECT_EQ(start_folder(p, "/fallback"), fs::path("/fallback"));
}

TEST(FrameRate, StatsOfKnownFrameTimes) {
    const FrameStats st = frame_stats({0.010, 0.020, 0.030, 0.040});
    EXPECT_EQ(st.frames, 4u);
    EXPECT_NEAR(st.mean_ms, 25.0, 1e-9);
    EXPECT_NEAR(st.max_ms, 40.0, 1e-9);
    EXPECT_NEAR(st.fps, 40.0, 1e-9);
    EXPECT_EQ(frame_stats({}).frames, 0u);
}

TEST(FrameRate, SlowFramesLowerTheLevelAndAFixedLevelStays) {
    FrameRate r;
    double now = 0.0;
    bool changed = false;
    for (int i = 0; i < 40 && !changed; ++i) changed = r.add(0.1, now += 0.1);  // 10 fps, simulated clock
    EXPECT_TRUE(changed);
    EXPECT_EQ(r.level(), 1);
    FrameRate fixed;
    fixed.fix_level(0);
    now = 0.0;
    for (int i = 0; i < 40; ++i) EXPECT_FALSE(fixed.add(0.1, now += 0.1));
    EXPECT_EQ(fixed.level(), 0);
}

}  // namespace
}  // namespace neatfx::app

namespace neatfx::app {
namespace {

TEST(Probe, IdsNestAtSlashesWithIndicesAsArraysAndAFrameForgetsTheLast) {
    Probe p;
    p.rect("cell_images/2", {1, 2, 3, 4});
    p.rect("cell_images/0", {5, 6, 7, 8});
    p.rect("fields/ttl_max", {0, 0, 10, 20});
    p.value("export_dialog/path", "a.gif");
    p.value("hint", "Click");
    const nlohmann::json j = p.json();
    EXPECT_EQ(j["cell_images"], nlohmann::json::parse("[[5, 6, 7, 8], null, [1, 2, 3, 4]]"));
    EXPECT_EQ(j["fields"]["ttl_max"], nlohmann::json::parse("[0, 0, 10, 20]"));
    EXPECT_EQ(j["export_dialog"]["path"], "a.gif");
    EXPECT_EQ(j["hint"], "Click");
    ASSERT_NE(p.find("fields/ttl_max"), nullptr);
    EXPECT_EQ(p.find("fields/ttl_max")->h, 20.0f);
    EXPECT_EQ(p.find("fields/other"), nullptr);
    p.rect("a/1", {});
    p.value("a/b", 3);  // clashes with the array: left out, never a throw
    EXPECT_NO_THROW(p.json());
    p.begin_frame();
    EXPECT_EQ(p.json(), nlohmann::json::object());
    EXPECT_EQ(p.find("fields/ttl_max"), nullptr);
}

}  // namespace
}  // namespace neatfx::app

namespace neatfx::app {
namespace {

TEST(LookWords, ColoursByHueAndBrightness) {
    EXPECT_EQ(colour_word({1.0f, 0.5f, 0.1f}), "orange");
    EXPECT_EQ(colour_word({0.1f, 0.3f, 1.0f}), "blue");
    EXPECT_EQ(colour_word({0.95f, 0.95f, 0.9f}), "white");
    EXPECT_EQ(colour_word({0.3f, 0.3f, 0.32f}), "grey");
    EXPECT_EQ(colour_word({0.25f, 0.02f, 0.02f}), "dark red");
    EXPECT_EQ(colour_word({1.0f, 0.3f, 0.7f}), "pink");
    EXPECT_EQ(colour_word({0.2f, 0.9f, 0.2f}), "green");
    EXPECT_EQ(colour_word({0.0f, 0.0f, 0.0f}), "black");
}

// Descriptors shaped by hand as evo::classify reads them: the words follow the motion, the rise
// and the colour, and the class names the noun.
TEST(LookWords, MotionRiseAndColourMakeTheCaption) {
    evo::Descriptor d;
    evo::Snapshot& s = d.at.back();
    s.alive = 1.0f;
    s.coverage = 0.1f;
    s.speed = 1.0f;
    s.extent = 1.0f;
    s.ring_spread = 1.0f;
    s.swirl = 0.6f;
    s.rise = 0.5f;
    s.colour = {1.0f, 0.5f, 0.1f};
    d.colour_by_age = {{{1.0f, 0.5f, 0.1f}, {1.0f, 0.5f, 0.1f}, {1.0f, 0.5f, 0.1f}}};
    EXPECT_EQ(look_words(d, fx::EffectClass::Generic), "rising orange swirl");
    EXPECT_EQ(look_words(d, fx::EffectClass::Trail), "swirling orange trail");
    s.swirl = 0.0f;
    s.rise = 0.0f;
    s.radial = 0.8f;
    s.anisotropy = 0.4f;
    s.colour = {0.1f, 0.3f, 1.0f};
    d.colour_by_age = {{{0.1f, 0.3f, 1.0f}, {0.1f, 0.3f, 1.0f}, {0.1f, 0.3f, 1.0f}}};
    EXPECT_EQ(look_words(d, fx::EffectClass::Generic), "blue burst");
    d.colour_by_age = {{{1.0f, 0.9f, 0.1f}, {1.0f, 0.5f, 0.1f}, {0.9f, 0.05f, 0.05f}}};
    d.colour_change = 0.9f;
    EXPECT_EQ(look_words(d, fx::EffectClass::Beam), "bursting yellow to red beam");
    s.coverage = 0.0f;
    EXPECT_EQ(look_words(d, fx::EffectClass::Generic), "dark");
}

}  // namespace
}  // namespace neatfx::app
