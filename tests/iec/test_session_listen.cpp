// The session listens (iec/session.h): rejections are marks that are never bred and never come
// back, the history the designer model reads follows the path to the generation on screen (undo
// rewinds it), a ranked selection keeps its order, and the session file keeps the rejections
// (format 4; a format-3 file loads with none).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "evo/descriptor.h"
#include "evo/variation.h"
#include "iec/session.h"
#include "iec/session_file.h"
#include "io/effect_file.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

TEST(SessionListen, ARejectedCandidateIsNeverBredAndNeverComesBack) {
    Session s(21);
    const std::vector<evo::EffectAsset> first(s.candidates().begin(), s.candidates().end());
    ASSERT_EQ(s.select(4), "");
    ASSERT_EQ(s.toggle_reject(4), "");  // rejecting the selected one drops it from the selection
    EXPECT_TRUE(s.selection().empty());
    EXPECT_EQ(s.new_generation(), "select a candidate first");
    ASSERT_EQ(s.toggle_reject(2), "");
    ASSERT_EQ(s.toggle_reject(7), "");
    ASSERT_EQ(s.select(0), "");
    EXPECT_EQ(std::vector<int>(s.rejected().begin(), s.rejected().end()), (std::vector<int>{4, 2, 7}));
    const std::vector<int> rejected = {4, 2, 7};
    // Several generations on: no offspring shown is a rejected one, or within its parent's
    // noise floor of one (slot 0 is the parent, kept).
    for (int g = 0; g < 3; ++g) {
        ASSERT_EQ(s.new_generation(), "");
        const double floor = evo::noise_floor(s.candidate(0).effect);
        for (int k = 0; k < kCandidates; ++k) {
            const evo::EffectAsset& c = s.candidate(k);
            const evo::Descriptor d = evo::describe(c.effect);
            for (int r : rejected) {
                const evo::EffectAsset& gone = first[static_cast<size_t>(r)];
                EXPECT_NE(c.lineage.id, gone.lineage.id);
                if (k > 0) {
                    EXPECT_GT(evo::descriptor_distance(d, evo::describe(gone.effect)), floor);
                }
            }
        }
        ASSERT_EQ(s.select(1), "");
    }
    // The nine were bred from the selection only, never from a rejected slot.
    EXPECT_EQ(s.generation(1).bred_from, std::vector<int>{0});
}

TEST(SessionListen, SelectingARejectedCandidateTakesTheRejectionBackAndSoDoesASecondReject) {
    Session s(3);
    ASSERT_EQ(s.toggle_reject(5), "");
    EXPECT_TRUE(s.is_rejected(5));
    ASSERT_EQ(s.toggle_select(5), "");
    EXPECT_FALSE(s.is_rejected(5));
    EXPECT_TRUE(s.is_selected(5));
    ASSERT_EQ(s.toggle_reject(5), "");
    ASSERT_EQ(s.toggle_reject(5), "");
    EXPECT_FALSE(s.is_rejected(5));
    EXPECT_NE(s.toggle_reject(9), "");  // out of range: a sentence, nothing changes
    EXPECT_NE(s.toggle_reject(-1), "");
}

TEST(SessionListen, TheHistoryFollowsThePathAndUndoRewindsIt) {
    Session s(8);
    ASSERT_EQ(s.select(3), "");
    ASSERT_EQ(s.toggle_select(6), "");  // ranked: 3 is the favourite, 6 second
    ASSERT_EQ(s.toggle_reject(1), "");
    ASSERT_EQ(s.new_generation(), "");
    EXPECT_EQ(s.generation(1).bred_from, (std::vector<int>{3, 6}));
    ASSERT_EQ(s.select(2), "");
    ASSERT_EQ(s.new_generation(), "");
    ASSERT_EQ(s.select(5), "");
    std::vector<evo::Gallery> h = s.galleries();
    ASSERT_EQ(h.size(), 3u);
    EXPECT_EQ(h[0].picked, (std::vector<size_t>{3, 6}));
    EXPECT_EQ(h[0].rejected, std::vector<size_t>{1});
    EXPECT_EQ(h[1].picked, std::vector<size_t>{2});
    EXPECT_EQ(h[2].picked, std::vector<size_t>{5});
    EXPECT_EQ(h[0].shown.size(), 9u);
    EXPECT_EQ(evo::descriptor_distance(h[2].shown[0], evo::describe(s.candidate(0).effect)), 0.0);
    ASSERT_EQ(s.undo(), "");  // back at generation 1: its own gallery and generation 0's
    h = s.galleries();
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[1].picked, std::vector<size_t>{2});
    ASSERT_EQ(s.go_to(0), "");
    EXPECT_EQ(s.galleries().size(), 1u);
}

TEST(SessionListen, TheSameSeedAndChoicesGiveTheSameNine) {
    auto run = [] {
        Session s(17);
        for (int g = 0; g < 4; ++g) {
            EXPECT_EQ(s.toggle_reject(8), "");
            EXPECT_EQ(s.select(g % 3), "");
            EXPECT_EQ(s.new_generation(), "");
        }
        return std::vector<evo::EffectAsset>(s.candidates().begin(), s.candidates().end());
    };
    EXPECT_EQ(run(), run());
}

TEST(SessionListen, RejectionsAreSavedAndAFormatThreeSessionLoadsWithNone) {
    Session s(5);
    ASSERT_EQ(s.toggle_reject(3), "");
    ASSERT_EQ(s.toggle_reject(1), "");
    ASSERT_EQ(s.select(0), "");
    const std::string text = session_to_text(s);
    const Session back = session_from_text(text);
    EXPECT_EQ(back.generation(0).rejected, (std::vector<int>{3, 1}));
    EXPECT_EQ(session_to_text(back), text);
    nlohmann::json both = nlohmann::json::parse(text);
    both["generations"][0]["rejected"] = {0};  // a slot both selected and rejected
    try {
        (void)session_from_json(both);
        ADD_FAILURE() << "a rejected slot that is also selected loaded";
    } catch (const SessionFileError& e) {
        EXPECT_STREQ(e.what(), "generations[0].rejected[0]: slot 0 is also selected");
    }

    // Stored by the build before rejections (format 3): a ranked selection, no "rejected" key.
    const std::filesystem::path file = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/iec/data/v3/generic_ranked.session";
    const nlohmann::json old = nlohmann::json::parse(testing::read_text(file));
    ASSERT_EQ(old["format"]["version"], 3);
    const Session v3 = load_session(file);
    ASSERT_EQ(v3.generation_count(), static_cast<int>(old["generations"].size()));
    EXPECT_EQ(v3.generation(0).selection, (std::vector<int>{4, 0}));
    EXPECT_EQ(v3.generation(1).bred_from, (std::vector<int>{4, 0}));
    const nlohmann::json now = nlohmann::json::parse(session_to_text(v3));
    EXPECT_EQ(now["format"]["version"], kSessionFormatVersion);
    for (size_t g = 0; g < old["generations"].size(); ++g) {
        EXPECT_TRUE(v3.generation(static_cast<int>(g)).rejected.empty());
        EXPECT_EQ(now["generations"][g]["rejected"], nlohmann::json::array());
        for (size_t c = 0; c < old["generations"][g]["candidates"].size(); ++c)  // as the effect format migrates them
            EXPECT_EQ(now["generations"][g]["candidates"][c],
                      io::effect_to_json(io::effect_from_json(old["generations"][g]["candidates"][c]))) << g << " " << c;
    }
    nlohmann::json early = old;  // format 3 had no rejections: the key is unknown there
    early["generations"][1]["rejected"] = nlohmann::json::array();
    EXPECT_THROW((void)session_from_json(early), SessionFileError);
}

}  // namespace
}  // namespace neatfx::iec
