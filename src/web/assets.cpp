// The pages' assets and the standalone export (web/assets.h).
#include "web/assets.h"

#include <array>

#include "io/atomic_write.h"
#include "render/image.h"
#include "render/texture.h"
#include "web/embedded.h"
#include "web/html.h"
#include "web/pages.h"
#include "web/preview.h"

namespace neatfx::web {

namespace {

struct Named {
    std::string_view name, type;
};
constexpr std::array<Named, 4> kAssets = {{
    {"preview.js", "text/javascript; charset=utf-8"},
    {"mesh.js", "text/javascript; charset=utf-8"},
    {"style.css", "text/css; charset=utf-8"},
    {"glow.png", "image/png"},
}};

std::string_view bytes_of(std::string_view name) {
    if (name == "preview.js") return kPreviewJs;
    if (name == "mesh.js") return kMeshJs;
    if (name == "style.css") return kStyleCss;
    static const std::string glow = render::encode_png(render::glow_image()).value_or("");
    return glow;
}

}  // namespace

std::optional<Asset> asset(std::string_view name) {
    for (const Named& a : kAssets)
        if (a.name == name) return Asset{a.type, bytes_of(a.name)};
    return std::nullopt;
}

std::vector<std::string_view> asset_names() {
    std::vector<std::string_view> names;
    for (const Named& a : kAssets) names.push_back(a.name);
    return names;
}

std::vector<std::string> write_standalone(const fx::CheckedEffect& effect, const std::string& title,
                                          const std::filesystem::path& folder, uint32_t seed) {
    PreviewOptions options;
    options.seed = seed;
    const Preview preview = make_preview(effect, options);
    const std::string page = standalone_page(title, preview);  // throws when unsupported
    std::error_code ec;
    std::filesystem::create_directory(folder, ec);
    if (!std::filesystem::is_directory(folder, ec)) throw PageError(folder.string() + ": not a folder and cannot be made");
    std::vector<std::string> files;
    auto write = [&](const std::string& name, std::string_view bytes) {
        const std::filesystem::path path = folder / name;
        if (std::string err = io::write_file_atomic(path, bytes); !err.empty()) throw PageError(err);
        files.push_back(path.string());
    };
    write("index.html", page);
    for (const Named& a : kAssets) write(std::string(a.name), bytes_of(a.name));
    return files;
}

}  // namespace neatfx::web
