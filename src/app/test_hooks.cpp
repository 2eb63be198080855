// --test-capture: the editor's own framebuffer as PNG and its state as JSON (app.h), so the
// real-window test can check what real input events did without guessing at pixels. Every
// file is written atomically (io::write_file_atomic): a reader never sees half of one.
#include <cstdio>
#include <system_error>

#include <nlohmann/json.hpp>

#include "app/app.h"
#include "io/atomic_write.h"
#include "render/image.h"
#include "render/render_target.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace neatfx::app {

namespace {

void write_or_say(const std::filesystem::path& path, const std::string& text) {
    if (const std::string err = io::write_file_atomic(path, text); !err.empty()) {
        std::fprintf(stderr, "neatfx: --test-capture: %s\n", err.c_str());
    }
}

}  // namespace

nlohmann::json App::test_state() const {
    nlohmann::json j = probe_.json();  // where the panels drew, and what they showed
    j["mode"] = mode_ == Mode::Zoom ? "zoom" : "grid";
    j["zoom_slot"] = zoom_slot_;
    j["current"] = session_.current();
    j["generations"] = session_.generation_count();
    j["selection"] = std::vector<int>(session_.selection().begin(), session_.selection().end());
    j["rejected"] = std::vector<int>(session_.rejected().begin(), session_.rejected().end());
    nlohmann::json ids = nlohmann::json::array();  // the nine's lineage ids: which effects are shown
    for (int s = 0; s < iec::kCandidates; ++s) ids.push_back(session_.candidate(s).lineage.id);
    j["candidate_ids"] = ids;
    j["hovered"] = main_screen_.hovered;  // the cell X rejects
    j["help"] = show_help_;
    j["paused"] = paused_;
    nlohmann::json live = nlohmann::json::array();
    for (int s = 0; s < iec::kCandidates; ++s) live.push_back(candidates_[s].system ? candidates_[s].system->count() : 0);
    j["particles"] = live;
    nlohmann::json gpu = nlohmann::json::array();  // which cells run on the GPU
    for (int s = 0; s < iec::kCandidates; ++s) gpu.push_back(candidates_[s].gpu.has_value());
    j["gpu"] = gpu;
    // Each cell's camera (yaw, pitch, distance, target x, y, z): the framing a test compares.
    nlohmann::json cams = nlohmann::json::array();
    for (int s = 0; s < iec::kCandidates; ++s) {
        const render::OrbitCamera& c = candidates_[s].camera;
        cams.push_back({c.yaw_deg, c.pitch_deg, c.distance, c.target.x, c.target.y, c.target.z});
    }
    j["cameras"] = cams;
    j["status"] = status_.text;
    j["tab"] = side_tab_;
    j["window"] = {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y};
    j["thumbnails_waiting"] = thumbnails_.queued();
    j["typing"] = settings_panel_.typing.id != 0;
    j["keyboard_taken"] = keyboard_taken();
    nlohmann::json favs = nlohmann::json::array();
    for (const iec::Favourite& f : session_.favourites())
        favs.push_back({{"generation", f.generation}, {"slot", f.slot}, {"name", f.name}});
    j["favourites"] = favs;
    nlohmann::json pins = nlohmann::json::array();  // the generation's pinned settings, by key
    for (const evo::Pin& p : session_.pins()) pins.push_back(std::string(p.field->key));
    j["pins"] = pins;
    // The running export's phase (not its counts: the state is rewritten when it changes) and
    // the last finished one, with the window frames drawn while it ran.
    if (export_job_) {
        j["export"]["kind"] = exports::kind_name(export_job_->request().kind);
        j["export"]["phase"] = exports::phase_name(export_job_->status().phase);
    } else {
        j["export"] = nullptr;
    }
    // The running search (its target, and whether progress has shown) and the last one ended.
    if (toward_job_) {
        j["toward"]["target"] = toward_name_;
        j["toward"]["started"] = toward_job_->evaluations() > 0;
        j["toward"]["cancelling"] = toward_job_->cancelling();
    } else {
        j["toward"] = nullptr;
    }
    j["publishing"] = publish_job_.valid();
    j["last_publish"] = {{"count", last_publish_.count},
                         {"outcome", last_publish_.outcome},
                         {"id", last_publish_.id},
                         {"url", last_publish_.url},
                         {"error", last_publish_.error},
                         {"frames_during", last_publish_.frames_during}};
    j["gallery_ids"] = session_.gallery_ids();
    j["last_toward"] = {{"count", last_toward_.count},
                        {"outcome", last_toward_.outcome},
                        {"target", last_toward_.target},
                        {"evaluations", last_toward_.evaluations},
                        {"start", last_toward_.start},
                        {"frames_during", last_toward_.frames_during},
                        {"cancel_ms", last_toward_.cancel_ms}};
    j["last_export"] = {{"count", last_export_.count},
                        {"outcome", last_export_.outcome},
                        {"path", last_export_.path},
                        {"frames_during", last_export_.frames_during}};
    return j;
}

void App::write_test_state() {
    std::error_code ec;
    std::filesystem::create_directories(options_.test_capture, ec);
    nlohmann::json j = test_state();
    const std::string text = j.dump();
    if (text == last_state_ && frame_ % 10 != 0) return;  // rewritten on change, and every 10th frame
    last_state_ = text;
    j["frame"] = frame_;
    write_or_say(options_.test_capture / "state.json", j.dump() + "\n");
}

void App::capture(const std::string& name) {
    std::error_code ec;
    std::filesystem::create_directories(options_.test_capture, ec);
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    const render::Image img = render::read_window_pixels(w, h);
    nlohmann::json j = test_state();
    j["frame"] = frame_;
    j["width"] = w;
    j["height"] = h;
    write_or_say(options_.test_capture / (name + ".json"), j.dump() + "\n");
    // The PNG last (atomic too): a test that sees it sees its JSON.
    if (const std::string err = render::write_png(options_.test_capture / (name + ".png"), img); !err.empty()) {
        std::fprintf(stderr, "neatfx: --test-capture: %s\n", err.c_str());
    }
}

}  // namespace neatfx::app
