// The editor's file actions: Save, Open and Export in full paths, from the folder last used.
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
    if (result.empty()) remember_folder(prefs_, path.parent_path().string());
    report(result, "Saved " + path.string());
}

void App::open_effect(const std::filesystem::path& typed) {
    const std::filesystem::path path = full_path(typed.string(), effects_folder());
    if (path.empty()) return error("type the path of a .neatfx file to open");
    const std::string result = session_.open_effect(path);
    if (result.empty()) remember_folder(prefs_, path.parent_path().string());
    report(result, "Opened " + path.string() + " as the seed of a new generation");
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
