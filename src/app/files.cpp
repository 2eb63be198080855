// The editor's file actions: Save, Open and Export in full paths, from the folder last used.
#include <algorithm>
#include <system_error>

#include "app/app.h"
#include "app/preferences.h"

namespace neatfx::app {

std::filesystem::path App::effects_folder() const { return start_folder(prefs_, default_effects_dir()); }

void App::save_effect(const std::filesystem::path& typed, const std::string& name) {
    const int slot = target_slot();
    if (slot < 0) return error("select a candidate to save");
    const std::filesystem::path path = effect_file_path(typed.string(), effects_folder());
    if (path.empty() || !path.has_filename()) return error("type a file name to save to");
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    const std::string result = session_.save_candidate(slot, path, name);
    if (result.empty()) remember_file(prefs_, path);
    report(result, "Saved " + path.string());
}

void App::open_effect(const std::filesystem::path& typed) { open_seed(typed, true); }

void App::open_preset(const std::filesystem::path& path) { open_seed(path, false); }

void App::open_seed(const std::filesystem::path& typed, bool remember) {
    const std::filesystem::path path = full_path(typed.string(), effects_folder());
    if (path.empty()) return error("type the path of a .neatfx file to open");
    const std::string result = session_.open_effect(path);
    if (result.empty() && remember) remember_file(prefs_, path);
    report(result, "Opened " + path.string() + " as the seed of a new generation");
    if (mode_ == Mode::Zoom) zoom_slot_ = 0;
}

void App::seed_from_star(int generation, int slot) {
    const iec::Favourite* f = session_.favourite(generation, slot);
    if (f == nullptr) return error("that star is gone");
    const evo::EffectAsset asset = session_.generation(generation).candidates[static_cast<size_t>(std::clamp(slot, 0, iec::kCandidates - 1))];
    const std::string name = f->name.empty() ? "a star" : f->name;
    report(session_.load_effect_as_seed(asset, name), "Seeded a new generation from " + name);
    if (mode_ == Mode::Zoom) zoom_slot_ = 0;
}

void App::start_export(int slot, exports::Request request) {
    if (export_job_) return error("an export is running: wait for it or cancel it (status bar)");
    if (slot < 0 || slot >= iec::kCandidates) return error("select a candidate to export");
    request.output = full_path(request.output.string(), effects_folder());
    if (request.output.empty()) return error("type a file name to export to");
    std::error_code ec;
    if (request.output.has_parent_path()) std::filesystem::create_directories(request.output.parent_path(), ec);
    if (const std::string bad = exports::check_request(request); !bad.empty()) return error(bad);
    remember_folder(prefs_, request.output.parent_path().string());
    export_started_frame_ = frame_;
    export_job_ = std::make_unique<exports::BackgroundExport>(std::move(request), session_.candidate(slot).effect);
}

}  // namespace neatfx::app
