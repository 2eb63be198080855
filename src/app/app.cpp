// The editor's window, main loop and actions (app.h).
#include "app/app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <system_error>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ImGui::TabItemCalcSize: a tab's size as the tab bar lays it out
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/style.h"
#include "app/words.h"
#include "fx/settings_schema.h"
#include "io/data_home.h"
#include "io/readable_text.h"
#include "render/offscreen.h"

namespace neatfx::app {

std::filesystem::path default_session_path() {
    const auto home = io::data_home();
    if (home.empty()) return "neatfx-session.json";
    return home / "neatfx" / "session.json";
}

std::filesystem::path default_effects_dir() {
    const auto home = io::data_home();
    if (home.empty()) return "effects";
    return home / "neatfx" / "effects";
}

bool display_available() {
    const char* x = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    if ((x == nullptr || *x == '\0') && (w == nullptr || *w == '\0')) return false;
    if (glfwInit() != GLFW_TRUE) return false;
    glfwTerminate();
    return true;
}

App::App(AppOptions o) : options_(std::move(o)) {}

App::~App() {
    toward_job_.reset();  // cancels and joins a running search
    export_job_.reset();  // cancels and joins a running export
    renderer_.reset();
    candidates_ = Candidates(pool_);  // the GL objects go while the context is current
    zoom_view_.release();
    if (imgui_ready_) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool App::start(std::string* err) {
    prefs_path_ = preferences_path();
    std::string warning;
    prefs_ = saved_prefs_ = load_preferences(prefs_path_, &warning);
    frame_rate_.adaptive = prefs_.adaptive_quality;
    if (options_.quality >= 0) frame_rate_.fix_level(options_.quality);
    open_session();
    if (!warning.empty()) error(warning);
    glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "neatfx: GLFW error %d: %s\n", code, text); });
    if (glfwInit() != GLFW_TRUE) {
        *err = "cannot initialise GLFW (no display?)";
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(options_.width, options_.height, "neatfx", nullptr, nullptr);
    if (window_ == nullptr) {
        *err = "cannot open a window with an OpenGL 3.3 core context";
        return false;
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    std::string rerr;
    renderer_ = render::Renderer::create(&rerr);
    if (!renderer_) {
        *err = "renderer: " + rerr;
        return false;
    }
    input_.install_mouse(window_);  // before ImGui's backend, which chains to it
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; write nothing into the working folder
    apply_style();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    input_.install_keys([this] { return keyboard_taken(); });
    ImGui_ImplOpenGL3_Init("#version 330 core");
    imgui_ready_ = true;
    set_title();
    return true;
}

void App::open_session() {
    const auto clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
    disk_.emplace(options_.session.empty() ? default_session_path() : options_.session, clock);
    iec::SessionAutosave::Opened opened = disk_->open([this] {
        const uint64_t seed = options_.seed ? *options_.seed
                                            : (uint64_t{std::random_device{}()} << 32) ^ std::random_device{}();
        return iec::Session(seed, options_.cls, &pool_);
    });
    session_ = std::move(opened.session);
    session_.set_thread_pool(&pool_);
    if (opened.error) error(opened.message);
    else if (!opened.message.empty()) info(opened.message);
}

void App::set_title() {
    std::string t = "neatfx - " + disk_->path().filename().string() + " - " + session_.label(session_.current());
    if (t != title_) {
        title_ = t;
        glfwSetWindowTitle(window_, t.c_str());
    }
}

void App::sync_candidates() {
    if (session_.revision() != synced_revision_ || session_.current() != synced_current_) {
        synced_revision_ = session_.revision();
        synced_current_ = session_.current();
        const std::string before = candidates_[zoom_slot_].key;
        candidates_.sync(session_);
        if (candidates_[zoom_slot_].key != before) zoom_view_.reframe();
    }
    candidates_.apply_framing(prefs_.shared_camera);
    candidates_.use_gpu(session_, prefs_.gpu_simulation);
}

View App::view() const {
    View v;
    v.mode = mode_;
    v.zoom_slot = zoom_slot_;
    v.target_slot = target_slot();
    v.paused = paused_;
    v.playback_speed = playback_speed_;
    v.show_help = show_help_;
    v.export_job = export_job_.get();
    v.toward_job = toward_job_.get();
    v.toward_name = toward_name_;
    v.fps = fps_;
    v.quality_level = frame_rate_.level();
    v.adaptive_quality = frame_rate_.adaptive;
    v.prefs = &prefs_;
    v.effects_folder = effects_folder();
    v.effects_home = default_effects_dir();
    v.session_path = disk_->path();
    v.style = view_style();
    if (v.target_slot >= 0) v.target_look = candidates_[v.target_slot].look;
    v.publishing = publish_job_.valid();
    v.publish_count = last_publish_.count;
    v.publish_error = last_publish_.outcome == "failed" ? last_publish_.error : "";
    return v;
}

// --- actions ---------------------------------------------------------------------------------

void App::info(const std::string& text) { status_ = {io::readable_text(text), false, (window_ ? glfwGetTime() : 0.0) + 4.0}; }
void App::error(const std::string& text) { status_ = {io::readable_text(text), true, (window_ ? glfwGetTime() : 0.0) + 8.0}; }
void App::report(const std::string& result, const std::string& ok) {
    if (!result.empty()) error(result);
    else if (!ok.empty()) info(ok);
}

void App::select(int slot, bool additive) {
    if (additive) report(session_.toggle_select(slot));
    else report(session_.select(slot, false));
}

void App::new_generation(iec::Steer steer) {
    const size_t parents = session_.selection().size();
    const std::string result = session_.new_generation(steer);
    if (result.empty()) prefs_.hint_done = true;  // the first-run hint has done its job
    const std::string how = steer == iec::Steer::MoreLikeThis ? " (more like this)"
                            : steer == iec::Steer::SurpriseMe ? " (surprise me)"
                                                              : "";
    report(result, (parents > 1 ? "New generation: crossover of " + std::to_string(parents) + " parents"
                                : std::string("New generation from the selected candidate")) + how);
}

void App::slider() {
    const std::vector<int> cells = session_.slider_cells();
    auto one = [](int slot) { return std::to_string(slot + 1); };
    if (cells.size() == 3) {
        report(session_.plane(cells[0], cells[1], cells[2]),
               "Plane of candidates " + one(cells[0]) + ", " + one(cells[1]) + " and " + one(cells[2]) +
                   ": pick the blend you like best");
    } else if (cells.size() == 2) {
        report(session_.slider(cells[0], cells[1]),
               "Slider from candidate " + one(cells[0]) + " to " + one(cells[1]) + ": pick the step you like best");
    } else {
        const std::string err = session_.aimed_slider();
        report(err.empty() ? err : "Slider: " + err,
               "Slider from candidate 1 toward where your picks point: pick the step you like best");
    }
}

void App::set_change(double strength) {
    iec::EvolutionSettings e = session_.evolution();
    e.strength = strength;
    report(session_.set_evolution(e), "Offspring make a " + std::string(change_words(strength)) + " from now on");
}

void App::set_refine(bool on) {
    iec::EvolutionSettings e = session_.evolution();
    e.refine = on;
    report(session_.set_evolution(e), on ? "Fine-tune on: small steps that still differ" : "Fine-tune off");
}

void App::set_evolution(const iec::EvolutionSettings& evolution) { report(session_.set_evolution(evolution)); }

void App::toggle_star(int slot) {
    if (slot < 0) slot = target_slot();
    if (slot < 0) return error("select a candidate to star it (click it), or zoom into one");
    const int g = session_.current();
    if (session_.favourite(g, slot) != nullptr) {
        report(session_.unstar(g, slot), "Star removed from candidate " + std::to_string(slot + 1));
    } else {
        report(session_.star(g, slot), "Candidate " + std::to_string(slot + 1) + " is a favourite: name it in the Stars tab");
    }
}
void App::toggle_reject(int slot) {
    if (slot < 0) slot = mode_ == Mode::Grid && main_screen_.hovered >= 0 ? main_screen_.hovered : target_slot();
    if (slot < 0) return error("point at a candidate to reject it (X), or use its Not this button");
    const bool was = session_.is_rejected(slot);
    report(session_.toggle_reject(slot),
           was ? "Candidate " + std::to_string(slot + 1) + " is no longer rejected"
               : "Not this: candidate " + std::to_string(slot + 1) + " is rejected and will not be bred");
}
void App::rename_favourite(int generation, int slot, const std::string& name) {
    report(session_.rename_favourite(generation, slot, name), name.empty() ? "" : "Named \"" + name + "\"");
}
void App::unstar(int generation, int slot) { report(session_.unstar(generation, slot), "Star removed"); }
void App::reset() { report(session_.reset(), "Reset: nine new random candidates"); }
void App::reset_as(fx::EffectClass cls) {
    report(session_.reset_as(cls), "Reset: nine new random " + std::string(fx::class_name(cls)) +
                                       " candidates (Ctrl+Z goes back)");
}
void App::undo() { report(session_.can_undo() ? session_.undo() : "nothing to undo"); }
void App::redo() { report(session_.can_redo() ? session_.redo() : "nothing to redo"); }
void App::go_to(int generation) {
    const std::string result = session_.go_to(generation);
    if (result.empty()) mode_ = Mode::Grid;  // the zoomed slot now holds another effect
    report(result, "Back at " + session_.label(generation) + " (a new generation branches)");
}
void App::edit_candidates(std::span<const int> slots, std::span<const fx::EffectSettings> values, const std::string& what,
                          std::span<const fx::SettingField* const> pin) {
    report(session_.edit_candidates(slots, values, what, pin),
           what + " changed" + (pin.empty() ? "" : " and pinned: offspring keep it") + " (Ctrl+Z undoes it)");
}
void App::unpin(const std::string& key) {
    const fx::SettingField* f = fx::find_setting(key);
    report(session_.unpin(key), (f ? std::string(f->label) : key) + " unpinned: offspring may vary it again (Ctrl+Z pins it)");
}
void App::clear_pins() { report(session_.clear_pins(), "Every pin is off: offspring may vary those settings again (Ctrl+Z pins them)"); }
void App::set_settings(const fx::EffectSettings& settings, const std::string& what) {
    report(session_.set_settings(settings), what + " changed for all nine (Ctrl+Z undoes it)");
}

void App::zoom(int slot) {
    zoom_slot_ = std::clamp(slot, 0, iec::kCandidates - 1);
    zoom_view_.reframe();
    mode_ = Mode::Zoom;
}
void App::unzoom() { mode_ = Mode::Grid; }
void App::restart_all() { candidates_.restart(); }
void App::set_paused(bool paused) { paused_ = paused; }
void App::step_once() { step_once_ = true; }
void App::set_playback_speed(float speed) { playback_speed_ = std::clamp(speed, 0.1f, 3.0f); }
void App::set_help(bool shown) { show_help_ = shown; }
void App::set_preferences(const Preferences& prefs) { prefs_ = prefs; }
void App::set_adaptive_quality(bool on) { frame_rate_.adaptive = on; }

int App::target_slot() const {
    if (mode_ == Mode::Zoom) return zoom_slot_;
    const auto sel = session_.selection();
    return sel.empty() ? -1 : sel.front();
}

void App::cancel_export() {
    if (export_job_) export_job_->cancel();
}

void App::poll_export() {
    if (!export_job_ || !export_job_->finished()) return;
    const exports::Result& r = export_job_->result();
    const std::string path = export_job_->request().output.string();
    ++last_export_.count;
    last_export_.path = path;
    last_export_.frames_during = frame_ - export_started_frame_;
    if (r.cancelled) {
        last_export_.outcome = "cancelled";
        info("Export cancelled; nothing was written");
    } else if (!r.error.empty()) {
        last_export_.outcome = "failed";
        error("export failed: " + r.error);
    } else {
        last_export_.outcome = "written";
        const auto kind = export_job_->request().kind;
        info("Exported " + path + (kind == exports::Kind::Flipbook ? " and " + exports::sidecar_path(path).filename().string() : ""));
    }
    if (r.ok() && !r.warnings.empty()) error(r.warnings.front());  // e.g. a texture fell back to the glow
    export_job_.reset();
}

// --- the frame ---------------------------------------------------------------------------------

void App::frame_ui() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos);
    ImGui::SetNextWindowSize(vp->WorkSize);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("##editor", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollWithMouse |
                     ImGuiWindowFlags_NoBackground);  // the clear colour is its background: one layer less to fill
    ImGui::PopStyleVar(2);
    probe_.begin_frame();
    toolbar_.Draw(session_, view(), *this, dialogs_, probe_);

    // A share of the window, and never less than the tabs' whole names need: a narrow window
    // narrows the stage, not the tabs (ImGui would shrink them and cut their names).
    const float side = std::max(std::clamp(vp->WorkSize.x * 0.3f, 300.0f, 420.0f), side_tabs_width_);
    const float status_h = ImGui::GetFrameHeightWithSpacing();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    ImGui::BeginChild("##stage", ImVec2(avail.x - side - ImGui::GetStyle().ItemSpacing.x, avail.y - status_h), false,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground);
    Stage stage{candidates_, *renderer_, input_.clicks()};
    if (mode_ == Mode::Grid) main_screen_.Draw(session_, view(), stage, *this, probe_);
    else zoom_view_.Draw(session_, view(), stage, *this, probe_);
    ImGui::EndChild();
    ImGui::SameLine();
    // The side panel: its tabs stay in place, the content under them scrolls.
    ImGui::BeginChild("##side", ImVec2(0, avail.y - status_h), false,
                      ImGuiWindowFlags_AlwaysUseWindowPadding | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    // Narrower tab padding, so the six names fit whole; ImGui lays the tabs out in BeginTabBar and
    // EndTabBar as well as in each BeginTabItem, so all three get it (and the content does not).
    constexpr float kTabPadding = 5.0f;
    const auto tab_padding = [] { ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(kTabPadding, ImGui::GetStyle().FramePadding.y)); };
    tab_padding();
    const bool tabs = ImGui::BeginTabBar("##tabs");
    ImGui::PopStyleVar();
    if (tabs) {
        // What the names need whole, as ImGui lays tabs out: each tab's own size (its label and
        // padding), the inner spacing between them, inside the panel's window padding.
        const ImGuiStyle& style = ImGui::GetStyle();
        float tabs_width = 2.0f * style.WindowPadding.x - style.ItemInnerSpacing.x;
        auto tab = [&](const char* name, const char* help, auto&& draw) {
            tab_padding();
            tabs_width += ImGui::TabItemCalcSize(name, false).x + style.ItemInnerSpacing.x;
            const bool open = ImGui::BeginTabItem(name);
            ImGui::PopStyleVar();
            probe_.rect(std::string("tabs/") + name, last_item_rect());
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", help);
            if (!open) return;
            side_tab_ = name;
            ImGui::BeginChild("##tab_content", ImVec2(0, 0), false);
            draw();
            ImGui::EndChild();
            ImGui::EndTabItem();
        };
        tab("Effect", "The selected candidate's settings, and those shared by all nine",
            [&] { settings_panel_.Draw(session_, view(), *this, probe_); });
        tab("Evolve", "How offspring are made from the candidates you pick", [&] { settings_panel_.DrawEvolution(session_, *this); });
        tab("History", "Every generation so far, as a tree: click one to go back to it", [&] { history_panel_.Draw(session_, *this, thumbnails_, probe_); });
        tab("Stars", "Your favourite candidates: name them, go back to them", [&] { favourites_panel_.Draw(session_, *this, probe_); });
        tab("Library", "Presets, your stars and recent files, to start a new generation from",
            [&] { library_panel_.Draw(session_, view(), *this, thumbnails_, probe_); });
        tab("Gallery", "A gallery server's effects (neatfx serve), to open as seeds; Publish sends yours there",
            [&] { gallery_panel_.Draw(view(), *this, thumbnails_, probe_); });
        tab_padding();
        ImGui::EndTabBar();
        ImGui::PopStyleVar();
        side_tabs_width_ = std::ceil(tabs_width);
    }
    ImGui::EndChild();
    thumbnails_.draw_queued(*renderer_, prefs_.background, view_style(), 1);  // one a frame: the rest wait

    // Status bar.
    const double now = glfwGetTime();
    const bool show_status = !status_.text.empty() && now < status_.until;
    // The running jobs' progress and Cancel, then the status message after them.
    if (export_job_) dialogs_.DrawExportProgress(view(), *this, probe_);
    if (export_job_ && toward_job_) ImGui::SameLine();
    if (toward_job_) TowardDialog::DrawProgress(view(), *this, probe_);
    const bool busy = export_job_ || toward_job_;
    if (busy && show_status) ImGui::SameLine();
    if (show_status) {
        ImGui::TextColored(status_.error ? kColourError : kColourInfo, "%s", status_.text.c_str());
    } else if (!busy) {
        const int on_gpu = candidates_.gpu_count();
        const std::string where = on_gpu == 0 ? "" : " on the processor  |  " + std::to_string(on_gpu) + " of 9 on the graphics card";
        ImGui::TextDisabled("%s  |  %zu particles%s  |  %.0f fps  |  F1 help", session_.label(session_.current()).c_str(),
                            candidates_.particle_count(), where.c_str(), fps_);
    }
    // The help before the dialogs: ImGui 1.86 asserts on a window that appears after a modal
    // opened in the same frame (? then Ctrl+O in one batch of keys).
    help_overlay_.Draw(view(), *this, probe_);
    dialogs_.Draw(session_, view(), *this, thumbnails_, probe_);
    ImGui::End();
    handle_keys();
    input_.clicks().clear();
}
void App::draw_imgui_frame() {
    ImGui::Render();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    glViewport(0, 0, w, h);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

int App::run() {
    double last = glfwGetTime();
    // --bench-frames: frames drawn before the timed ones (the nine built, the level settled).
    const uint64_t bench_warmup = options_.bench_frames > 0 ? 90 : 0;
    while (!glfwWindowShouldClose(window_)) {
        input_.poll();
        const double now = glfwGetTime();
        const double dt = std::min(now - last, 0.1);
        if (frame_ > 0) frame_rate_.add(now - last, now);
        if (frame_ == bench_warmup) frame_rate_.clear_history();
        last = now;
        fps_ = frame_rate_.fps();

        sync_candidates();
        poll_export();
        poll_toward();
        poll_publish();
        if (!paused_) {
            candidates_.step(dt * playback_speed_);
        } else if (step_once_) {
            candidates_.step_fixed();
        }
        step_once_ = false;

        input_.deliver_held();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        frame_ui();
        // A field about to take the keyboard gets what is typed meanwhile, in order.
        input_.end_frame(settings_panel_.typing.pending() || dialogs_.text_pending);
        draw_imgui_frame();

        ++frame_;
        const bool bench_done = options_.bench_frames > 0 && frame_ >= bench_warmup + uint64_t(options_.bench_frames) + 1;
        const bool last_frame = (options_.frames > 0 && frame_ >= static_cast<uint64_t>(options_.frames)) ||
                                glfwWindowShouldClose(window_) || bench_done;
        if (!options_.test_capture.empty()) {
            if (capture_requested_) {
                char name[32];
                std::snprintf(name, sizeof name, "capture-%03d", ++capture_count_);
                capture(name);
            }
            if (last_frame) capture("exit");
        }
        capture_requested_ = false;
        glfwSwapBuffers(window_);
        if (std::string e = disk_->tick(session_); !e.empty()) error(e);
        save_prefs_if_changed();
        set_title();
        if (!options_.test_capture.empty()) write_test_state();
        if (last_frame) break;
    }
    if (options_.bench_frames > 0) print_bench();
    toward_job_.reset();  // closing the editor cancels a search: its nine never enter
    if (export_job_) {  // closing the editor cancels the export (one already writing completes)
        export_job_->cancel();
        export_job_->wait();
        const exports::Result& r = export_job_->result();
        const std::string path = export_job_->request().output.string();
        if (r.cancelled) std::fprintf(stderr, "neatfx: the export to %s was cancelled: the editor closed\n", path.c_str());
        else if (!r.error.empty()) std::fprintf(stderr, "neatfx: export failed: %s\n", r.error.c_str());
        export_job_.reset();
    }
    disk_->tick(session_, /*at_exit=*/true);
    if (std::string e = disk_->finish(); !e.empty()) {
        std::fprintf(stderr, "neatfx: the session could not be saved: %s\n", e.c_str());
        return 1;
    }
    return 0;
}

render::RenderStyle App::view_style() const {
    render::RenderStyle st;
    st.intensity = prefs_.glow;
    st.ground_grid = prefs_.ground_grid;
    st.grid_spacing = prefs_.grid_spacing;
    st.tone_map = frame_rate_.level() < 1;
    st.trail_ribbon = prefs_.trail_ribbon;
    return st;
}

void App::save_prefs_if_changed() {
    if (options_.quality < 0) prefs_.adaptive_quality = frame_rate_.adaptive;
    if (prefs_ == saved_prefs_ || ImGui::IsAnyItemActive()) return;
    if (const std::string e = save_preferences(prefs_path_, prefs_); !e.empty()) error("preferences: " + e);
    saved_prefs_ = prefs_;  // a failing disk is reported once per change, not every frame
}

void App::print_bench() const {
    const FrameStats st = frame_stats(frame_rate_.history());
    const char* gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    const Rect* cell = probe_.find("cell_images/0");
    const Rect c = cell != nullptr ? *cell : Rect{};
    if (options_.bench_json) {
        std::printf("{\"frames\": %zu, \"mean_ms\": %.2f, \"median_ms\": %.2f, \"p95_ms\": %.2f, \"max_ms\": %.2f, "
                    "\"fps\": %.1f, \"quality_level\": %d, \"quality\": \"%s\", \"adaptive\": %s, "
                    "\"window\": [%d, %d], \"cell\": [%d, %d], \"particles\": %zu, \"renderer\": \"%s\"}\n",
                    st.frames, st.mean_ms, st.median_ms, st.p95_ms, st.max_ms, st.fps, frame_rate_.level(),
                    quality_name(frame_rate_.level()), frame_rate_.adaptive ? "true" : "false", w, h, int(c.w), int(c.h),
                    candidates_.particle_count(), gl_renderer != nullptr ? gl_renderer : "?");
    } else {
        std::printf("%zu frames: mean %.2f ms, median %.2f ms, p95 %.2f ms (%.1f fps), quality %s, window %dx%d, "
                    "cells %dx%d, %zu particles, %s\n",
                    st.frames, st.mean_ms, st.median_ms, st.p95_ms, st.fps, quality_name(frame_rate_.level()), w, h,
                    int(c.w), int(c.h), candidates_.particle_count(), gl_renderer != nullptr ? gl_renderer : "?");
    }
}

int run_editor(const AppOptions& options) {
    App app(options);
    std::string err;
    if (!app.start(&err)) {
        std::fprintf(stderr, "neatfx: the editor cannot start: %s\n", err.c_str());
        return 1;
    }
    return app.run();
}

}  // namespace neatfx::app
