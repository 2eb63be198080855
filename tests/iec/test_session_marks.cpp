// The session's favourites (stars with names, kept in the session file since format 3; a stored
// format-2 file loads without any) and one field edited across several candidates, each keeping its other genes.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "iec/session_file.h"

namespace neatfx::iec {
namespace {

using nlohmann::json;

TEST(SessionFavourites, StarNameUnstarAndNoUndoStep) {
    Session s(7);
    s.select(2);
    ASSERT_EQ(s.new_generation(), "");
    const uint64_t rev = s.revision();
    EXPECT_EQ(s.star(1, 4, "fire"), "");
    EXPECT_GT(s.revision(), rev);
    EXPECT_EQ(s.star(0, 2), "");
    ASSERT_EQ(s.favourites().size(), 2u);
    EXPECT_EQ(s.favourites()[0], (Favourite{1, 4, "fire"}));
    ASSERT_NE(s.favourite(0, 2), nullptr);
    EXPECT_EQ(s.favourite(0, 2)->name, "");
    EXPECT_EQ(s.favourite(0, 3), nullptr);
    // Starring again renames (or keeps the name); renaming a candidate with no star is refused.
    EXPECT_EQ(s.star(0, 2, "smoke"), "");
    EXPECT_EQ(s.favourite(0, 2)->name, "smoke");
    EXPECT_EQ(s.star(0, 2), "");
    EXPECT_EQ(s.favourite(0, 2)->name, "smoke");
    EXPECT_NE(s.rename_favourite(0, 5, "x"), "");
    EXPECT_EQ(s.rename_favourite(1, 4, "blue fire"), "");
    EXPECT_EQ(s.favourite(1, 4)->name, "blue fire");
    // Stars are marks, not generations: undo still steps over generations only.
    EXPECT_EQ(s.generation_count(), 2);
    EXPECT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 0);
    EXPECT_EQ(s.favourites().size(), 2u);
    EXPECT_EQ(s.unstar(1, 4), "");
    EXPECT_EQ(s.unstar(1, 4), "");
    ASSERT_EQ(s.favourites().size(), 1u);
    EXPECT_EQ(s.favourites()[0].slot, 2);
}

TEST(SessionFavourites, MisuseIsRefusedWithAMessage) {
    Session s(8);
    EXPECT_NE(s.star(1, 0), "");   // no generation 1
    EXPECT_NE(s.star(0, 9), "");   // no slot 9
    EXPECT_NE(s.star(-1, 0), "");
    EXPECT_TRUE(s.favourites().empty());
    // Names are cleaned like every text of the session (no control characters).
    EXPECT_EQ(s.star(0, 1, "a\x01" "b"), "");
    EXPECT_EQ(s.favourite(0, 1)->name, "a?b");
}

TEST(SessionFavourites, KeptInTheSessionFileAndAnEmptyListWhenThereAreNone) {
    Session s(9);
    const json plain = json::parse(session_to_text(s));
    EXPECT_EQ(plain["favourites"], json::array());
    EXPECT_EQ(session_from_json(plain).favourites().size(), 0u);
    json missing = plain;  // format 3 requires the list
    missing.erase("favourites");
    EXPECT_THROW((void)session_from_json(missing), SessionFileError);
    ASSERT_EQ(s.star(0, 3, "sparks"), "");
    const std::string text = session_to_text(s);
    const Session back = session_from_text(text);
    ASSERT_EQ(back.favourites().size(), 1u);
    EXPECT_EQ(back.favourites()[0], (Favourite{0, 3, "sparks"}));
    EXPECT_EQ(session_to_text(back), text);
    // The cache writes the same bytes.
    SessionTextCache cache;
    EXPECT_EQ(cache.text(s), text);
}

TEST(SessionFavourites, BadEntriesAreRefusedNamingTheField) {
    Session s(10);
    ASSERT_EQ(s.star(0, 3), "");
    const json good = json::parse(session_to_text(s));
    auto error_of = [](const json& j) {
        try {
            (void)session_from_json(j);
        } catch (const SessionFileError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    json j = good;
    j["favourites"][0]["generation"] = 5;
    EXPECT_EQ(error_of(j).rfind("favourites[0].generation", 0), 0u) << error_of(j);
    j = good;
    j["favourites"][0]["slot"] = 9;
    EXPECT_EQ(error_of(j).rfind("favourites[0].slot", 0), 0u) << error_of(j);
    j = good;
    j["favourites"][0].erase("name");
    EXPECT_EQ(error_of(j).rfind("favourites[0].name", 0), 0u) << error_of(j);
    j = good;
    j["favourites"].push_back(j["favourites"][0]);
    EXPECT_EQ(error_of(j).rfind("favourites[1]", 0), 0u) << error_of(j);
    j = good;
    j["favourites"] = 3;
    EXPECT_EQ(error_of(j).rfind("favourites", 0), 0u) << error_of(j);
}

TEST(SessionEdit, OneFieldAcrossSeveralCandidatesKeepsEachOnesOtherGenes) {
    Session s(11);
    const int slots[] = {1, 4, 7};
    std::vector<fx::EffectSettings> values;
    std::vector<evo::EffectAsset> before;
    for (int slot : slots) {
        before.push_back(s.candidate(slot));
        fx::EffectSettings v = s.candidate(slot).effect->settings;
        v.fade_in = 0.25f;
        values.push_back(v);
    }
    const evo::EffectAsset untouched = s.candidate(0);
    ASSERT_EQ(s.edit_candidates(slots, values, "fade in"), "");
    EXPECT_EQ(s.generation_count(), 2);  // one edit, one undo step
    for (size_t k = 0; k < 3; ++k) {
        fx::EffectSettings want = before[k].effect->settings;
        want.fade_in = 0.25f;
        EXPECT_EQ(s.candidate(slots[k]).effect->settings, want) << slots[k];
        EXPECT_EQ(s.candidate(slots[k]).effect->genome, before[k].effect->genome);
    }
    EXPECT_EQ(s.candidate(0), untouched);
    EXPECT_EQ(s.undo(), "");
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(s.candidate(slots[k]), before[k]);
    // One set per slot, or nothing changes.
    EXPECT_NE(s.edit_candidates(slots, std::span(values.data(), 2), "x"), "");
    values[1].ttl_max = values[1].ttl_min / 2;  // invalid
    EXPECT_NE(s.edit_candidates(slots, values, "x"), "");
    EXPECT_EQ(s.generation_count(), 2);
}

TEST(SessionFavourites, VersionTwoSessionsLoadWithNoFavouritesAndSaveAsTheCurrentVersion) {
    // Stored by the build before favourites (format 2); a "favourites" key was not part of it.
    const std::filesystem::path dir = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/iec/data/v2";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".session") continue;
        ++files;
        std::ifstream in(entry.path(), std::ios::binary);
        const json old = json::parse(in);
        ASSERT_EQ(old["format"]["version"], 2);
        const Session s = load_session(entry.path());
        EXPECT_EQ(s.generation_count(), static_cast<int>(old["generations"].size()));
        EXPECT_TRUE(s.favourites().empty());
        const json now = json::parse(session_to_text(s));
        EXPECT_EQ(now["format"]["version"], kSessionFormatVersion);
        EXPECT_EQ(now["favourites"], json::array());
        for (size_t g = 0; g < old["generations"].size(); ++g) {  // the tree and its effects as they were
            const json &a = old["generations"][g], &b = now["generations"][g];
            for (const char* k : {"parent", "origin", "selection", "bred_from", "source"}) EXPECT_EQ(b[k], a[k]) << g << k;
            for (size_t c = 0; c < a["candidates"].size(); ++c) {
                EXPECT_EQ(b["candidates"][c]["genome"], a["candidates"][c]["genome"]) << g << "/" << c;
                EXPECT_EQ(b["candidates"][c]["lineage"], a["candidates"][c]["lineage"]) << g << "/" << c;
            }
        }
        for (const char* k : {"current", "undo", "redo", "rng", "class"}) EXPECT_EQ(now[k], old[k]) << k;
        json with_stars = old;
        with_stars["favourites"] = json::array();
        EXPECT_THROW((void)session_from_json(with_stars), SessionFileError) << "format 2 had no favourites";
    }
    EXPECT_GE(files, 1);
}

}  // namespace
}  // namespace neatfx::iec
