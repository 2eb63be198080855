// A gallery effect page on disk for the browser test (test_preview.sh): web::effect_page of an effect
// file with a made-up lineage (two ancestors) and two children, its assets under assets/ as the
// server serves them, and links.txt naming the links the page must hold.
// Usage: web_page_fixture EFFECT.neatfx DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/effect_file.h"
#include "web/assets.h"
#include "web/pages.h"

using neatfx::gallery::EffectRecord;

namespace {

bool write(const std::filesystem::path& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: web_page_fixture EFFECT.neatfx DIR\n");
        return 2;
    }
    try {
        const neatfx::evo::EffectAsset file = neatfx::io::load_effect(argv[1]);
        const std::filesystem::path dir = argv[2];
        std::filesystem::create_directories(dir / "assets");
        const EffectRecord first{"00000000000000a1", "First <spark>", "ana", "generic", {}, 1700000000, 0, 0};
        const EffectRecord second{"00000000000000b2", "Second & co", "bo", "generic", {first.id}, 1700000100, 4.5, 2};
        const EffectRecord self{"00000000000000c3", "The \"one\"", "cy", "generic", {second.id}, 1700000200, 0, 0};
        const std::vector<EffectRecord> ancestors{first, second};
        const std::vector<EffectRecord> children{
            {"00000000000000d4", "Child one", "di", "generic", {self.id}, 1700000300, 0, 0},
            {"00000000000000e5", "Child two", "ed", "generic", {self.id}, 1700000400, 0, 0}};
        const std::string page =
            neatfx::web::effect_page(self, ancestors, children, neatfx::web::make_preview(file.effect));
        bool ok = write(dir / "effect.html", page);
        for (const std::string_view name : neatfx::web::asset_names())
            ok = ok && write(dir / "assets" / std::string(name), neatfx::web::asset(name)->bytes);
        std::string links;
        for (const EffectRecord& r : ancestors) links += "/effects/" + r.id + "\n";
        for (const EffectRecord& r : children) links += "/effects/" + r.id + "\n";
        links += "/api/effects/" + self.id + "\n";
        ok = ok && write(dir / "links.txt", links);
        if (!ok) {
            std::fprintf(stderr, "web_page_fixture: cannot write into %s\n", argv[2]);
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "web_page_fixture: %s\n", e.what());
        return 1;
    }
    return 0;
}
