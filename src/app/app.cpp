/// The editor's window, main loop, session persistence and test hooks (app.h).
#include "app/app.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <system_error>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/input.h"
#include "app/style.h"
#include "app/words.h"
#include "iec/session_file.h"
#include "render/offscreen.h"

namespace neatfx::app {

namespace {

std::filesystem::path data_home() {
    if (const char* x = std::getenv("XDG_DATA_HOME"); x != nullptr && *x == '/') return x;
    if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return std::filesystem::path(h) / ".local/share";
    return {};
}

}  // namespace

std::filesystem::path default_session_path() {
    const auto home = data_home();
    if (home.empty()) return "neatfx-session.json";
    return home / "neatfx" / "session.json";
}

std::filesystem::path default_effects_dir() {
    const auto home = data_home();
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

App::App(AppOptions o) : options(std::move(o)) {}

App::~App() {
    export_job.reset();  // cancels and joins a running export
    renderer.reset();
    candidates = Candidates(pool);  // the GL objects go while the context is current
    zoom_target = GlTarget();
    if (imgui_ready_) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool App::start(std::string* err) {
    prefs_path = preferences_path();
    std::string warning;
    prefs = saved_prefs_ = load_preferences(prefs_path, &warning);
    frame_rate.adaptive = prefs.adaptive_quality;
    if (options.quality >= 0) frame_rate.fix_level(options.quality);
    load_or_create_session();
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
    window_ = glfwCreateWindow(options.width, options.height, "neatfx", nullptr, nullptr);
    if (window_ == nullptr) {
        *err = "cannot open a window with an OpenGL 3.3 core context";
        return false;
    }
    glfwSetWindowUserPointer(window_, this);
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    std::string rerr;
    renderer = render::Renderer::create(&rerr);
    if (!renderer) {
        *err = "renderer: " + rerr;
        return false;
    }
    // Mouse: ours first, ImGui's backend chains to it. Keys and characters: ours after, forwarding.
    glfwSetMouseButtonCallback(window_, &AppCallbacks::mouse);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; write nothing into the working folder
    apply_style();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    AppCallbacks::install(window_);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    imgui_ready_ = true;
    set_title();
    return true;
}

void App::load_or_create_session() {
    session_path = options.session.empty() ? default_session_path() : options.session;
    std::error_code ec;
    if (session_path.has_parent_path()) std::filesystem::create_directories(session_path.parent_path(), ec);
    if (std::filesystem::exists(session_path, ec)) {
        try {
            session = iec::load_session(session_path);
            session.set_thread_pool(&pool);
            info("Reopened " + session_path.string());
            return;
        } catch (const std::exception& e) {
            // Never overwrite what the designer had: keep the bad file beside it.
            std::filesystem::path kept = session_path;
            kept += ".bad";
            for (int k = 1; std::filesystem::exists(kept, ec) && k < 1000; ++k) {
                kept = session_path;
                kept += ".bad" + std::to_string(k);
            }
            std::filesystem::rename(session_path, kept, ec);
            error(std::string(e.what()) + " (kept as " + kept.filename().string() + "; started a new session)");
        }
    }
    const uint64_t seed = options.seed ? *options.seed : (uint64_t{std::random_device{}()} << 32) ^ std::random_device{}();
    session = iec::Session(seed, options.cls, &pool);
    try {
        iec::save_session(session_path, session, save_cache_);
        session.mark_saved();
    } catch (const std::exception& e) {
        error(e.what());
    }
}

void App::autosave(bool at_exit) {
    const double now = glfwGetTime();
    if (std::string e = save_writer_.take_error(); !e.empty()) {
        last_save_failure_ = now;
        save_retry_ = true;  // what failed was marked saved when it was queued
        error("autosave failed: " + e);
    }
    if (!session.dirty() && !save_retry_) return;
    if (!at_exit && now - last_save_failure_ < 2.0) return;  // retry a failing disk every two seconds
    std::string text = save_cache_.text(session);
    if (std::string e = iec::session_size_error(session_path, text.size()); !e.empty()) {
        last_save_failure_ = now;
        error("autosave failed: " + e);
        return;
    }
    save_writer_.save(session_path, std::move(text));
    session.mark_saved();
    save_retry_ = false;
}

void App::set_title() {
    std::string t = "neatfx - " + session_path.filename().string() + " - " + session.label(session.current());
    if (t != title_) {
        title_ = t;
        glfwSetWindowTitle(window_, t.c_str());
    }
}

void App::sync_candidates() {
    if (session.revision() == synced_revision_ && session.current() == synced_current_) return;
    synced_revision_ = session.revision();
    synced_current_ = session.current();
    const std::string before = candidates[zoom_slot].key;
    candidates.sync(session);
    if (candidates[zoom_slot].key != before) zoom_reframe = true;
}

Rect last_item_rect() {
    const ImVec2 lo = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
    return {lo.x, lo.y, size.x, size.y};
}

// --- actions ---------------------------------------------------------------------------------

void App::info(const std::string& text) { status = {text, false, (window_ ? glfwGetTime() : 0.0) + 4.0}; }
void App::error(const std::string& text) { status = {text, true, (window_ ? glfwGetTime() : 0.0) + 8.0}; }
void App::report(const std::string& result, const std::string& ok) {
    if (!result.empty()) error(result);
    else if (!ok.empty()) info(ok);
}

void App::select(int slot, bool additive) {
    if (additive) report(session.toggle_select(slot));
    else report(session.select(slot, false));
}

void App::new_generation(iec::Steer steer) {
    const size_t parents = session.selection().size();
    const std::string result = session.new_generation(steer);
    if (result.empty()) prefs.hint_done = true;  // the first-run hint has done its job
    const std::string how = steer == iec::Steer::MoreLikeThis ? " (more like this)"
                            : steer == iec::Steer::SurpriseMe ? " (surprise me)"
                                                              : "";
    report(result, (parents > 1 ? "New generation: crossover of " + std::to_string(parents) + " parents"
                                : std::string("New generation from the selected candidate")) + how);
}

void App::set_change(double strength) {
    iec::EvolutionSettings e = session.evolution();
    e.strength = strength;
    report(session.set_evolution(e), "Offspring make a " + std::string(change_words(strength)) + " from now on");
}

void App::set_refine(bool on) {
    iec::EvolutionSettings e = session.evolution();
    e.refine = on;
    report(session.set_evolution(e), on ? "Fine-tune on: small steps that still differ" : "Fine-tune off");
}

void App::toggle_star(int slot) {
    if (slot < 0) slot = target_slot();
    if (slot < 0) return error("select a candidate to star it (click it), or zoom into one");
    const int g = session.current();
    if (session.favourite(g, slot) != nullptr) {
        report(session.unstar(g, slot), "Star removed from candidate " + std::to_string(slot + 1));
    } else {
        report(session.star(g, slot), "Candidate " + std::to_string(slot + 1) + " is a favourite: name it in the Stars tab");
    }
}
void App::reset() { report(session.reset(), "Reset: nine new random candidates"); }
void App::reset_as(fx::EffectClass cls) {
    report(session.reset_as(cls), "Reset: nine new random " + std::string(fx::class_name(cls)) +
                                      " candidates (Ctrl+Z goes back)");
}
void App::undo() { report(session.can_undo() ? session.undo() : "nothing to undo"); }
void App::redo() { report(session.can_redo() ? session.redo() : "nothing to redo"); }
void App::go_to(int generation) { report(session.go_to(generation), "Back at " + session.label(generation) + " (a new generation branches)"); }

void App::zoom(int slot) {
    zoom_slot = std::clamp(slot, 0, iec::kCandidates - 1);
    zoom_reframe = true;
    mode = Mode::Zoom;
}

render::OrbitCamera App::zoom_home(float aspect) {
    const std::string& key = candidates[zoom_slot].key;
    if (zoom_home_cache_.key != key || std::abs(zoom_home_cache_.aspect - aspect) > 1e-3f) {
        zoom_home_cache_.key = key;
        zoom_home_cache_.aspect = aspect;
        zoom_home_cache_.camera = render::auto_frame(session.candidate(zoom_slot).effect, kCandidateSeed, kFov,
                                                     std::clamp(aspect, 0.2f, 5.0f));
    }
    return zoom_home_cache_.camera;
}
void App::unzoom() { mode = Mode::Grid; }

void App::restart_all() { candidates.restart(); }

int App::target_slot() const {
    if (mode == Mode::Zoom) return zoom_slot;
    const auto sel = session.selection();
    return sel.empty() ? -1 : sel.front();
}

void App::cancel_export() {
    if (export_job) export_job->cancel();
}

void App::poll_export() {
    if (!export_job || !export_job->finished()) return;
    const exports::Result& r = export_job->result();
    const std::string path = export_job->request().output.string();
    ++last_export.count;
    last_export.path = path;
    last_export.frames_during = frame - export_started_frame_;
    if (r.cancelled) {
        last_export.outcome = "cancelled";
        info("Export cancelled; nothing was written");
    } else if (!r.error.empty()) {
        last_export.outcome = "failed";
        error("export failed: " + r.error);
    } else {
        last_export.outcome = "written";
        const auto kind = export_job->request().kind;
        info("Exported " + path + (kind == exports::Kind::Flipbook ? " and " + exports::sidecar_path(path).filename().string() : ""));
    }
    if (r.ok() && !r.warnings.empty()) error(r.warnings.front());  // e.g. a texture fell back to the glow
    export_job.reset();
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
    field_rects.clear();
    toolbar.Draw(*this);

    const float side = std::clamp(vp->WorkSize.x * 0.27f, 280.0f, 380.0f);
    const float status_h = ImGui::GetFrameHeightWithSpacing();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    ImGui::BeginChild("##stage", ImVec2(avail.x - side - ImGui::GetStyle().ItemSpacing.x, avail.y - status_h), false,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground);
    if (mode == Mode::Grid) main_screen.Draw(*this);
    else zoom_view.Draw(*this);
    ImGui::EndChild();
    ImGui::SameLine();
    // The side panel: its tabs stay in place, the content under them scrolls.
    ImGui::BeginChild("##side", ImVec2(0, avail.y - status_h), false,
                      ImGuiWindowFlags_AlwaysUseWindowPadding | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    if (ImGui::BeginTabBar("##tabs")) {
        auto tab = [&](const char* name, const char* help, auto&& draw) {
            const bool open = ImGui::BeginTabItem(name);
            tab_rects[name] = last_item_rect();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", help);
            if (!open) return;
            side_tab = name;
            ImGui::BeginChild("##tab_content", ImVec2(0, 0), false);
            draw();
            ImGui::EndChild();
            ImGui::EndTabItem();
        };
        tab("Effect", "The selected candidate's settings, and those shared by all nine", [&] { settings_panel.Draw(*this); });
        tab("Evolve", "How offspring are made from the candidates you pick", [&] { settings_panel.DrawEvolution(*this); });
        tab("History", "Every generation so far, as a tree: click one to go back to it", [&] { history_panel.Draw(*this); });
        tab("Stars", "Your favourite candidates: name them, go back to them", [&] { favourites_panel.Draw(*this); });
        ImGui::EndTabBar();
    }
    ImGui::EndChild();

    // Status bar.
    const double now = glfwGetTime();
    const bool show_status = !status.text.empty() && now < status.until;
    if (export_job) toolbar.DrawExportProgress(*this);  // and the status message after it
    if (export_job && show_status) ImGui::SameLine();
    if (show_status) {
        ImGui::TextColored(status.error ? kColourError : kColourInfo, "%s", status.text.c_str());
    } else if (!export_job) {
        ImGui::TextDisabled("%s  |  %zu particles  |  %.0f fps  |  F1 help", session.label(session.current()).c_str(),
                            candidates.particle_count(), fps);
    }
    toolbar.DrawDialogs(*this);
    help_overlay.Draw(*this);
    ImGui::End();
    handle_keys();
    clicks.clear();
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
    const uint64_t bench_warmup = options.bench_frames > 0 ? 90 : 0;
    while (!glfwWindowShouldClose(window_)) {
        AppCallbacks::flush(*this);
        prev_poll_time_ = poll_time_;
        poll_time_ = glfwGetTime();
        glfwPollEvents();
        click_queue_.swap(clicks);
        click_queue_.clear();
        const double now = glfwGetTime();
        const double dt = std::min(now - last, 0.1);
        if (frame > 0) frame_rate.add(now - last, now);
        if (frame == bench_warmup) frame_rate.clear_history();
        last = now;
        fps = frame_rate.fps();

        sync_candidates();
        poll_export();
        if (!paused) {
            candidates.step(dt * playback_speed);
        } else if (step_once) {
            candidates.step_fixed();
        }
        step_once = false;

        AppCallbacks::deliver_held(*this);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        frame_ui();
        // A field about to take the keyboard gets what is typed meanwhile, in order.
        if (typing.pending() || toolbar.text_pending) hold_typing();
        else release_typing();
        hold_for_shortcut_ = false;
        draw_imgui_frame();

        ++frame;
        const bool bench_done = options.bench_frames > 0 && frame >= bench_warmup + uint64_t(options.bench_frames) + 1;
        const bool last_frame = (options.frames > 0 && frame >= static_cast<uint64_t>(options.frames)) ||
                                glfwWindowShouldClose(window_) || bench_done;
        if (!options.test_capture.empty()) {
            if (capture_requested_) {
                char name[32];
                std::snprintf(name, sizeof name, "capture-%03d", ++capture_count_);
                capture(name);
            }
            if (last_frame) capture("exit");
        }
        capture_requested_ = false;
        glfwSwapBuffers(window_);
        autosave();
        save_prefs_if_changed();
        set_title();
        if (!options.test_capture.empty()) write_test_state();
        if (last_frame) break;
    }
    if (options.bench_frames > 0) print_bench();
    if (export_job) {  // closing the editor cancels the export (one already writing completes)
        export_job->cancel();
        export_job->wait();
        const exports::Result& r = export_job->result();
        const std::string path = export_job->request().output.string();
        if (r.cancelled) std::fprintf(stderr, "neatfx: the export to %s was cancelled: the editor closed\n", path.c_str());
        else if (!r.error.empty()) std::fprintf(stderr, "neatfx: export failed: %s\n", r.error.c_str());
        export_job.reset();
    }
    autosave(/*at_exit=*/true);
    save_writer_.flush();
    if (std::string e = save_writer_.take_error(); !e.empty()) {
        std::fprintf(stderr, "neatfx: the session could not be saved: %s\n", e.c_str());
        return 1;
    }
    return 0;
}

render::RenderStyle App::view_style() const {
    render::RenderStyle st;
    st.intensity = prefs.glow;
    st.ground_grid = prefs.ground_grid;
    st.grid_spacing = prefs.grid_spacing;
    st.tone_map = frame_rate.level() < 1;
    return st;
}

void App::save_prefs_if_changed() {
    if (options.quality < 0) prefs.adaptive_quality = frame_rate.adaptive;
    if (prefs == saved_prefs_ || ImGui::IsAnyItemActive()) return;
    if (const std::string e = save_preferences(prefs_path, prefs); !e.empty()) error("preferences: " + e);
    saved_prefs_ = prefs;  // a failing disk is reported once per change, not every frame
}

void App::print_bench() const {
    const FrameStats st = frame_stats(frame_rate.history());
    const char* gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    const Rect& c = cell_image_rects[0];
    if (options.bench_json) {
        std::printf("{\"frames\": %zu, \"mean_ms\": %.2f, \"median_ms\": %.2f, \"p95_ms\": %.2f, \"max_ms\": %.2f, "
                    "\"fps\": %.1f, \"quality_level\": %d, \"quality\": \"%s\", \"adaptive\": %s, "
                    "\"window\": [%d, %d], \"cell\": [%d, %d], \"particles\": %zu, \"renderer\": \"%s\"}\n",
                    st.frames, st.mean_ms, st.median_ms, st.p95_ms, st.max_ms, st.fps, frame_rate.level(),
                    quality_name(frame_rate.level()), frame_rate.adaptive ? "true" : "false", w, h, int(c.w), int(c.h),
                    candidates.particle_count(), gl_renderer != nullptr ? gl_renderer : "?");
    } else {
        std::printf("%zu frames: mean %.2f ms, median %.2f ms, p95 %.2f ms (%.1f fps), quality %s, window %dx%d, "
                    "cells %dx%d, %zu particles, %s\n",
                    st.frames, st.mean_ms, st.median_ms, st.p95_ms, st.fps, quality_name(frame_rate.level()), w, h,
                    int(c.w), int(c.h), candidates.particle_count(), gl_renderer != nullptr ? gl_renderer : "?");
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
