// The session's gallery links (iec/session.h, format 6 of iec/session_file.h): which effects came
// from or went to a gallery server, kept in the session file so the editor's "Branch of" survives
// a restart; checked ids, not an undo step; a format-5 file loads with none.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "iec/session.h"
#include "iec/session_file.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

using json = nlohmann::json;

TEST(SessionGallery, ALinkIsCheckedKeptByTheFileAndNotUndone) {
    Session s(31);
    const std::string lineage = s.candidate(2).lineage.id;
    EXPECT_EQ(s.note_gallery_id(lineage, "0123456789abcdef"), "");
    EXPECT_NE(s.note_gallery_id("../etc", "0123456789abcdef").find("lineage id"), std::string::npos);
    EXPECT_NE(s.note_gallery_id(lineage, "a b").find("not a gallery id"), std::string::npos);
    EXPECT_NE(s.note_gallery_id(lineage, "").find("not a gallery id"), std::string::npos);
    EXPECT_EQ(s.gallery_ids().size(), 1u);
    ASSERT_EQ(s.select(2), "");
    ASSERT_EQ(s.new_generation(), "");
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.gallery_ids().at(lineage), "0123456789abcdef") << "a link is a fact, not an edit: undo keeps it";
    const std::string text = session_to_text(s);
    EXPECT_EQ(json::parse(text)["gallery_ids"], (json{{lineage, "0123456789abcdef"}}));
    const Session back = session_from_text(text);
    EXPECT_EQ(back.gallery_ids(), s.gallery_ids());
    EXPECT_EQ(session_to_text(back), text);
}

TEST(SessionGallery, ABadLinkInAFileIsNamed) {
    Session s(32);
    json j = json::parse(session_to_text(s));
    j["gallery_ids"] = {{"ok-lineage", "has space"}};
    try {
        (void)session_from_text(j.dump());
        FAIL() << "a bad gallery id loaded";
    } catch (const SessionFileError& e) {
        EXPECT_NE(std::string(e.what()).find("gallery_ids.ok-lineage: not a gallery id"), std::string::npos) << e.what();
    }
    j["gallery_ids"] = json::array();
    EXPECT_THROW((void)session_from_text(j.dump()), SessionFileError);
}

TEST(SessionGallery, AFormat5SessionLoadsWithNoLinksAndAsItWas) {
    const std::filesystem::path dir = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/iec/data/v5";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".session") continue;
        ++files;
        SCOPED_TRACE(entry.path().string());
        const json old = json::parse(testing::read_text(entry.path()));
        ASSERT_EQ(old["format"]["version"], 5);
        ASSERT_FALSE(old.contains("gallery_ids"));
        const Session s = load_session(entry.path());
        EXPECT_TRUE(s.gallery_ids().empty());
        json now = json::parse(session_to_text(s));
        EXPECT_EQ(now["format"]["version"], kSessionFormatVersion);
        EXPECT_EQ(now["gallery_ids"], json::object());
        // Everything else exactly as format 5 saved it.
        now.erase("gallery_ids");
        now["format"]["version"] = 5;
        EXPECT_EQ(now, old);
        json wrong = old;  // a format-5 file cannot hold links: the key is an unknown field
        wrong["gallery_ids"] = json::object();
        EXPECT_THROW((void)session_from_text(wrong.dump()), SessionFileError);
    }
    EXPECT_GE(files, 1) << "no format-5 session in " << dir;
}

}  // namespace
}  // namespace neatfx::iec
