/// --test-capture: the editor's own framebuffer as PNG and its state as JSON (app.h), so the
/// real-window test can check what real input events did without guessing at pixels. Every
/// file is written atomically (io::write_file_atomic): a reader never sees half of one.
#include <cstdio>
#include <system_error>

#include <nlohmann/json.hpp>

#include "app/app.h"
#include "io/atomic_write.h"
#include "render/image.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace neatfx::app {

namespace {

nlohmann::json rect_json(const Rect& r) { return {r.x, r.y, r.w, r.h}; }

void write_or_say(const std::filesystem::path& path, const std::string& text) {
    if (const std::string err = io::write_file_atomic(path, text); !err.empty()) {
        std::fprintf(stderr, "neatfx: --test-capture: %s\n", err.c_str());
    }
}

}  // namespace

/// The state a test checks: mode, generation, selection and where things were drawn.
static nlohmann::json test_state(const App& app) {
    nlohmann::json j;
    j["mode"] = app.mode == Mode::Zoom ? "zoom" : "grid";
    j["zoom_slot"] = app.zoom_slot;
    j["current"] = app.session.current();
    j["generations"] = app.session.generation_count();
    j["selection"] = std::vector<int>(app.session.selection().begin(), app.session.selection().end());
    j["help"] = app.show_help;
    j["paused"] = app.paused;
    nlohmann::json cells = nlohmann::json::array();
    for (const Rect& r : app.cell_rects) cells.push_back(rect_json(r));
    j["cells"] = cells;
    nlohmann::json images = nlohmann::json::array();
    for (const Rect& r : app.cell_image_rects) images.push_back(rect_json(r));
    j["cell_images"] = images;
    j["effect_view"] = rect_json(app.effect_rect);
    j["graph"] = rect_json(app.graph_rect);
    nlohmann::json live = nlohmann::json::array();
    for (int s = 0; s < iec::kCandidates; ++s) live.push_back(app.candidates[s].system ? app.candidates[s].system->count() : 0);
    j["particles"] = live;
    // Each cell's camera (yaw, pitch, distance, target x, y, z): the framing a test compares.
    nlohmann::json cams = nlohmann::json::array();
    for (int s = 0; s < iec::kCandidates; ++s) {
        const render::OrbitCamera& c = app.candidates[s].camera;
        cams.push_back({c.yaw_deg, c.pitch_deg, c.distance, c.target.x, c.target.y, c.target.z});
    }
    j["cameras"] = cams;
    j["help_window"] = app.show_help ? rect_json(app.help_rect) : nlohmann::json(nullptr);
    j["status"] = app.status.text;
    j["tab"] = app.side_tab;
    nlohmann::json fields = nlohmann::json::object();
    for (const auto& [key, r] : app.field_rects) fields[key] = rect_json(r);
    j["fields"] = fields;
    j["typing"] = app.typing.id != 0;
    j["keyboard_taken"] = app.keyboard_taken();
    j["settings_note"] = app.settings_panel.last_note;  // the last explanation shown next to a field
    nlohmann::json tabs = nlohmann::json::object();
    for (const auto& [name, r] : app.tab_rects) tabs[name] = rect_json(r);
    j["tabs"] = tabs;
    j["hint"] = app.main_screen.hint.empty() ? nlohmann::json(nullptr) : nlohmann::json(app.main_screen.hint);
    nlohmann::json stars = nlohmann::json::array();
    for (const Rect& r : app.star_rects) stars.push_back(rect_json(r));
    j["star_buttons"] = stars;
    nlohmann::json favs = nlohmann::json::array();
    for (const iec::Favourite& f : app.session.favourites())
        favs.push_back({{"generation", f.generation}, {"slot", f.slot}, {"name", f.name}});
    j["favourites"] = favs;
    nlohmann::json dialog = nullptr;
    if (app.export_dialog.open) {
        dialog = {{"path", app.toolbar.export_path},
                  {"replace", app.export_dialog.replace},
                  {"gif", rect_json(app.export_dialog.gif)},
                  {"export", rect_json(app.export_dialog.go)}};
    }
    j["export_dialog"] = dialog;
    // The running export's phase (not its counts: the state is rewritten when it changes) and
    // the last finished one, with the window frames drawn while it ran.
    nlohmann::json running = nullptr;
    if (app.export_job) {
        running = {{"kind", exports::kind_name(app.export_job->request().kind)},
                   {"phase", exports::phase_name(app.export_job->status().phase)},
                   {"cancel_button", rect_json(app.export_cancel_rect)}};
    }
    j["export"] = running;
    j["last_export"] = {{"count", app.last_export.count},
                        {"outcome", app.last_export.outcome},
                        {"path", app.last_export.path},
                        {"frames_during", app.last_export.frames_during}};
    return j;
}

void App::write_test_state() {
    std::error_code ec;
    std::filesystem::create_directories(options.test_capture, ec);
    nlohmann::json j = test_state(*this);
    const std::string text = j.dump();
    if (text == last_state_ && frame % 30 != 0) return;  // rewritten on change (and now and then)
    last_state_ = text;
    j["frame"] = frame;
    write_or_say(options.test_capture / "state.json", j.dump() + "\n");
}

void App::capture(const std::string& name) {
    std::error_code ec;
    std::filesystem::create_directories(options.test_capture, ec);
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    const render::Image img = read_window_pixels(w, h);
    nlohmann::json j = test_state(*this);
    j["frame"] = frame;
    j["width"] = w;
    j["height"] = h;
    write_or_say(options.test_capture / (name + ".json"), j.dump() + "\n");
    // The PNG last (atomic too): a test that sees it sees its JSON.
    if (const std::string err = render::write_png(options.test_capture / (name + ".png"), img); !err.empty()) {
        std::fprintf(stderr, "neatfx: --test-capture: %s\n", err.c_str());
    }
}

}  // namespace neatfx::app
