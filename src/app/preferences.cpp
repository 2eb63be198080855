/// The preferences file (preferences.h).
#include "app/preferences.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_write.h"

namespace neatfx::app {

namespace {

using json = nlohmann::json;

/// Bigger files are not preferences: refused unread.
constexpr std::uintmax_t kMaxBytes = 64 * 1024;

template <class T, class Check>
void read(const json& j, const char* key, T& out, Check ok, std::string* bad) {
    const auto it = j.find(key);
    if (it == j.end()) return;
    try {
        T v = it->template get<T>();
        if (ok(v)) {
            out = std::move(v);
            return;
        }
    } catch (const json::exception&) {
    }
    if (bad->empty()) *bad = std::string("\"") + key + "\" is not valid";
}

bool finite01(float v) { return std::isfinite(v) && v >= 0.0f && v <= 1.0f; }

}  // namespace

std::filesystem::path preferences_path() {
    if (const char* x = std::getenv("XDG_CONFIG_HOME"); x != nullptr && *x == '/')
        return std::filesystem::path(x) / "neatfx" / "preferences.json";
    if (const char* h = std::getenv("HOME"); h != nullptr && *h == '/')
        return std::filesystem::path(h) / ".config" / "neatfx" / "preferences.json";
    return {};
}

Preferences load_preferences(const std::filesystem::path& path, std::string* warning) {
    Preferences p;
    std::error_code ec;
    if (path.empty() || !std::filesystem::exists(path, ec)) return p;
    const auto size = std::filesystem::file_size(path, ec);
    std::string bad;
    json j;
    if (ec || size > kMaxBytes) {
        bad = "the file is too large";
    } else {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        j = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
        if (!j.is_object()) bad = "not a JSON object";
    }
    if (bad.empty()) {
        const auto any = [](const auto&) { return true; };
        read(j, "ground_grid", p.ground_grid, any, &bad);
        read(j, "grid_spacing", p.grid_spacing, [](float v) { return std::isfinite(v) && v >= 0.0f && v <= 1000.0f; }, &bad);
        read(j, "glow", p.glow, [](float v) { return std::isfinite(v) && v >= 0.05f && v <= 16.0f; }, &bad);
        read(j, "shared_camera", p.shared_camera, any, &bad);
        read(j, "trail_ribbon", p.trail_ribbon, any, &bad);
        read(j, "hint_done", p.hint_done, any, &bad);
        read(j, "adaptive_quality", p.adaptive_quality, any, &bad);
        read(j, "gpu_simulation", p.gpu_simulation, any, &bad);
        read(j, "last_folder", p.last_folder, [](const std::string& s) { return s.size() < 4096; }, &bad);
        std::vector<float> bg;
        read(j, "background", bg, [](const std::vector<float>& v) { return v.size() == 3 && std::all_of(v.begin(), v.end(), finite01); }, &bad);
        if (bg.size() == 3) p.background = glm::vec4(bg[0], bg[1], bg[2], 1.0f);
        read(j, "recent_folders", p.recent_folders, [](const std::vector<std::string>& v) { return v.size() <= 64; }, &bad);
        if (p.recent_folders.size() > kMaxRecentFolders) p.recent_folders.resize(kMaxRecentFolders);
        read(j, "recent_files", p.recent_files, [](const std::vector<std::string>& v) { return v.size() <= 64; }, &bad);
        if (p.recent_files.size() > kMaxRecentFiles) p.recent_files.resize(kMaxRecentFiles);
        const auto field = [](const std::string& s) { return s.size() <= kMaxGalleryField; };
        read(j, "gallery_server", p.gallery_server, field, &bad);
        read(j, "gallery_token", p.gallery_token, field, &bad);
    }
    if (!bad.empty() && warning != nullptr) *warning = "preferences " + path.string() + ": " + bad + "; the defaults are used";
    return p;
}

std::string save_preferences(const std::filesystem::path& path, const Preferences& p) {
    if (path.empty()) return "";
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    const json j = {{"ground_grid", p.ground_grid},
                    {"grid_spacing", p.grid_spacing},
                    {"background", {p.background.r, p.background.g, p.background.b}},
                    {"glow", p.glow},
                    {"shared_camera", p.shared_camera},
                    {"trail_ribbon", p.trail_ribbon},
                    {"hint_done", p.hint_done},
                    {"adaptive_quality", p.adaptive_quality},
                    {"gpu_simulation", p.gpu_simulation},
                    {"last_folder", p.last_folder},
                    {"recent_folders", p.recent_folders},
                    {"recent_files", p.recent_files},
                    {"gallery_server", p.gallery_server},
                    {"gallery_token", p.gallery_token}};
    return io::write_file_atomic(path, j.dump(2) + "\n", 0600);
}

std::filesystem::path start_folder(const Preferences& prefs, const std::filesystem::path& fallback) {
    std::error_code ec;
    if (!prefs.last_folder.empty() && std::filesystem::is_directory(prefs.last_folder, ec)) return prefs.last_folder;
    return fallback;
}

std::filesystem::path full_path(const std::string& typed, const std::filesystem::path& folder) {
    if (typed.empty()) return {};
    std::filesystem::path p(typed);
    if (typed == "~" || typed.rfind("~/", 0) == 0) {
        const char* home = std::getenv("HOME");
        if (home != nullptr && *home == '/') p = std::filesystem::path(home) / typed.substr(std::min<size_t>(typed.size(), 2));
    }
    if (p.is_relative()) p = folder / p;
    return p.lexically_normal();
}

std::filesystem::path effect_file_path(const std::string& typed, const std::filesystem::path& folder) {
    std::filesystem::path p = full_path(typed, folder);
    if (p.empty() || !p.has_filename() || p.extension() == ".neatfx") return p;
    p += ".neatfx";
    return p;
}

namespace {

void put_first(std::vector<std::string>& list, const std::string& item, size_t cap) {
    list.erase(std::remove(list.begin(), list.end(), item), list.end());
    list.insert(list.begin(), item);
    if (list.size() > cap) list.resize(cap);
}

}  // namespace

void remember_folder(Preferences& prefs, const std::string& folder) {
    if (folder.empty()) return;
    prefs.last_folder = folder;
    put_first(prefs.recent_folders, folder, kMaxRecentFolders);
}

void remember_file(Preferences& prefs, const std::filesystem::path& file) {
    if (file.empty()) return;
    put_first(prefs.recent_files, file.string(), kMaxRecentFiles);
    remember_folder(prefs, file.parent_path().string());
}

}  // namespace neatfx::app
