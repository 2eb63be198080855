// The preset library (presets/ at the repository root, listed when the test runs): enough presets,
// each loads with the strict effect loader, is of the class its name says, is no dud, runs a
// second with finite, bounded state, and has its recipe in scripts/make_presets.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "evo/descriptor.h"
#include "evo/variation.h"
#include "io/effect_file.h"
#include "tests/fx/fx_test_util.h"

namespace neatfx {
namespace {

const std::filesystem::path kPresets = std::filesystem::path(NEATFX_SOURCE_DIR) / "presets";

std::vector<std::filesystem::path> preset_files() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kPresets))
        if (entry.is_regular_file() && entry.path().extension() == ".neatfx") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// The class a preset's name says, from the words in it; nullopt where the name does not say.
std::optional<fx::EffectClass> class_named(const std::string& stem) {
    std::vector<std::string> words;
    std::stringstream in(stem);
    for (std::string w; std::getline(in, w, '_');) words.push_back(w);
    auto has = [&](std::initializer_list<const char*> any) {
        return std::any_of(any.begin(), any.end(),
                           [&](const char* w) { return std::find(words.begin(), words.end(), w) != words.end(); });
    };
    if (has({"trail", "trails", "streaks"})) return fx::EffectClass::Trail;
    if (has({"plane", "floor"})) return fx::EffectClass::Plane;
    if (has({"beam", "laser", "lightning", "arc"})) return fx::EffectClass::Beam;
    return std::nullopt;
}

TEST(Presets, TheLibraryHoldsAtLeast24CoveringEveryClass) {
    const auto files = preset_files();
    EXPECT_GE(files.size(), 24u);
    std::vector<fx::EffectClass> classes;
    for (const auto& f : files) classes.push_back(io::load_effect(f).effect.get().cls);
    for (fx::EffectClass c : fx::testing::kAllClasses)
        EXPECT_NE(std::find(classes.begin(), classes.end(), c), classes.end()) << "no preset of class " << fx::class_name(c);
}

TEST(Presets, EachLoadsIsOfItsNamedClassAndIsNoDud) {
    for (const auto& f : preset_files()) {
        SCOPED_TRACE(f.filename().string());
        evo::EffectAsset asset;
        ASSERT_NO_THROW(asset = io::load_effect(f));
        EXPECT_FALSE(asset.metadata.name.empty());
        if (const auto cls = class_named(f.stem().string())) {
            EXPECT_EQ(fx::class_name(asset.effect.get().cls), fx::class_name(*cls));
        }
        EXPECT_STREQ(evo::dud_reason(evo::describe(asset.effect)), "");
    }
}

TEST(Presets, EachRunsASecondWithFiniteBoundedState) {
    for (const auto& f : preset_files()) {
        SCOPED_TRACE(f.filename().string());
        const evo::EffectAsset asset = io::load_effect(f);
        fx::System system(asset.effect, /*seed=*/7);
        const int steps = int(std::lround(1.0 / fx::kFixedStep));
        size_t most = 0;
        for (int i = 0; i < steps; ++i) {
            system.step_fixed();
            ASSERT_TRUE(fx::testing::all_finite(system)) << "at step " << i;
            ASSERT_LE(system.count(), system.capacity());
            most = std::max(most, system.count());
        }
        EXPECT_GT(most, 0u) << "nothing alive in its first second";
        const fx::ElementView v = system.elements();
        for (size_t k = 0; k < system.element_count(); ++k) {
            // A second at the schema's top speed and gravity is far inside 100 units.
            ASSERT_LT(std::abs(v.px[k]) + std::abs(v.py[k]) + std::abs(v.pz[k]), 100.0f);
            for (float c : {v.r[k], v.g[k], v.b[k], v.alpha[k]}) {
                ASSERT_GE(c, 0.0f);
                ASSERT_LE(c, 1.0f);
            }
            ASSERT_GE(v.size[k], 0.0f);
        }
    }
}

TEST(Presets, EachHasItsRecipeInTheScriptThatMakesThem) {
    std::ifstream in(std::filesystem::path(NEATFX_SOURCE_DIR) / "scripts" / "make_presets");
    ASSERT_TRUE(in);
    std::stringstream text;
    text << in.rdbuf();
    for (const auto& f : preset_files())
        EXPECT_NE(text.str().find("name=\"" + f.stem().string() + "\""), std::string::npos)
            << f.filename() << " has no recipe in scripts/make_presets";
}

}  // namespace
}  // namespace neatfx
