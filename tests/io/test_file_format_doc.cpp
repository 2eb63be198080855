// docs/file-format.md's settings table is the schema table (fx/settings_schema.h) written out:
// this test builds the table from the schema and compares it with the document. After changing
// the schema, run it with NEATFX_UPDATE_DOCS=1 to rewrite the table, and read the diff.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fx/settings_schema.h"

namespace neatfx::fx {
namespace {

constexpr const char* kBegin = "<!-- settings table: generated from fx/settings_schema.cpp -->\n";
constexpr const char* kEnd = "<!-- end of settings table -->\n";

std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string value(const SettingField& f, double v) {
    switch (f.type) {
        case FieldType::Flag: return v != 0.0 ? "true" : "false";
        case FieldType::Choice: return "`" + std::string(f.choices[static_cast<size_t>(v)]) + "`";
        case FieldType::Text: return "`\"\"`";
        default: return number(v);
    }
}

std::string markdown_table() {
    static const char* kClassNames[] = {"generic", "beam", "plane", "trail"};
    std::string t = "| field | type | unit | range | default | in the editor |\n|---|---|---|---|---|---|\n";
    for (const SettingField& f : settings_schema()) {
        std::string type, range;
        switch (f.type) {
            case FieldType::Count: type = "integer"; range = number(f.lo) + " … " + number(f.hi); break;
            case FieldType::Number: type = "number"; range = number(f.lo) + " … " + number(f.hi); break;
            case FieldType::Flag: type = "boolean"; break;
            case FieldType::Choice:
                type = "string";
                for (std::string_view c : f.choices) range += (range.empty() ? "" : " ") + ("`" + std::string(c) + "`");
                break;
            case FieldType::Text: type = "string"; range = "≤ " + number(f.hi) + " bytes"; break;
        }
        std::string def = value(f, f.defaults[0]);
        for (int c = 1; c < kEffectClassCount; ++c)
            if (f.defaults[static_cast<size_t>(c)] != f.defaults[0])
                def += "; " + std::string(kClassNames[c]) + ": " + value(f, f.defaults[static_cast<size_t>(c)]);
        t += "| `" + std::string(f.key) + "` | " + type + " | " + std::string(f.unit) + " | " + range + " | " +
             def + " | " + std::string(f.label) + ": " + std::string(f.tooltip) + " |\n";
    }
    return t;
}

TEST(FileFormatDoc, TheSettingsTableIsTheSchema) {
    const std::filesystem::path path = std::filesystem::path(NEATFX_SOURCE_DIR) / "docs/file-format.md";
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string doc = ss.str();
    const size_t begin = doc.find(kBegin), end = doc.find(kEnd);
    ASSERT_NE(begin, std::string::npos) << "docs/file-format.md lacks the marker " << kBegin;
    ASSERT_NE(end, std::string::npos) << "docs/file-format.md lacks the marker " << kEnd;
    const size_t from = begin + std::string(kBegin).size();
    const std::string table = markdown_table();
    if (const char* update = std::getenv("NEATFX_UPDATE_DOCS"); update && std::string(update) == "1") {
        doc.replace(from, end - from, table);
        std::ofstream(path) << doc;
        return;
    }
    EXPECT_EQ(doc.substr(from, end - from), table)
        << "the settings table differs from the schema: run this test with NEATFX_UPDATE_DOCS=1";
}

}  // namespace
}  // namespace neatfx::fx
