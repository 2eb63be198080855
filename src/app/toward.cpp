// The editor's Evolve toward (app.h, actions.h): the target chosen as a candidate, a star, an
// effect file or a reference clip (framed automatically or seen from its typed camera), the
// search started on threads of its own, and its nine entered when it ends.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.h"
#include "app/preferences.h"
#include "clip/clip.h"
#include "clip/target.h"
#include "io/effect_file.h"

namespace neatfx::app {

namespace {

/// "candidate 3 of Gen 4": a candidate as a search's target is named in the history.
std::string where(int generation, int slot) {
    return "candidate " + std::to_string(slot + 1) + " of Gen " + std::to_string(generation);
}

}  // namespace

void App::start_evolve_toward(const TowardTarget& target, double seconds) {
    if (toward_job_) return error("a search is running: wait for it or cancel it (status bar)");
    evo::EffectAsset asset;
    std::string name;
    std::optional<search::TargetDistance> by_clip;
    switch (target.kind) {
        case TowardTarget::Kind::Candidate:
            if (target.slot < 0 || target.slot >= iec::kCandidates) return error("select a candidate to evolve toward");
            asset = session_.candidate(target.slot);
            name = asset.metadata.name.empty() ? where(session_.current(), target.slot) : asset.metadata.name;
            break;
        case TowardTarget::Kind::Star: {
            const iec::Favourite* f = session_.favourite(target.generation, target.slot);
            if (f == nullptr) return error("that star is gone: pick another");
            asset = session_.generation(target.generation).candidates[static_cast<size_t>(target.slot)];
            name = !f->name.empty()              ? f->name
                   : !asset.metadata.name.empty() ? asset.metadata.name
                                                  : "the star, " + where(target.generation, target.slot);
            break;
        }
        case TowardTarget::Kind::File: {
            const std::filesystem::path path = full_path(target.file.string(), effects_folder());
            if (path.empty() || !path.has_filename())
                return error("type the path of a .neatfx file or a clip (.gif, .png, a folder of .png) to evolve toward");
            std::string camera_error;
            const std::optional<render::CameraPose> camera = clip::target_camera(path, target.camera, "camera", &camera_error);
            if (!camera_error.empty()) return error(path.filename().string() + ": " + camera_error);
            try {
                if (clip::is_clip_path(path)) {
                    // A clip is judged by its look, seen from its own camera when the designer
                    // typed it; the candidates are of the class on screen, bred from its first
                    // candidate's settings (as the CLI's --class template).
                    clip::ClipTarget clip_target = clip::clip_target(clip::read_clip(path));
                    clip_target.splat.camera = camera;
                    auto want = std::make_shared<const clip::ClipTarget>(std::move(clip_target));
                    asset = session_.candidate(0);
                    by_clip = search::TargetDistance{
                        [want](const fx::CheckedEffect& e) { return clip::clip_distance(*want, e); }, clip::kNoiseFloor};
                } else {
                    asset = io::load_effect(path);
                }
            } catch (const io::EffectFileError& e) {
                return error(e.what());
            } catch (const clip::ClipError& e) {
                return error(e.what());
            }
            remember_folder(prefs_, path.parent_path().string());
            name = by_clip || asset.metadata.name.empty() ? path.stem().string() : asset.metadata.name;
            break;
        }
    }
    const search::SearchOptions o = session_.toward_options(0, seconds, asset.effect->cls);
    if (const std::string bad = search::validate_search(o); !bad.empty()) return error("evolve toward: " + bad);
    toward_name_ = iec::clean_text(name, 120);
    toward_started_frame_ = frame_;
    toward_job_ = by_clip ? std::make_unique<search::BackgroundSearch>(std::move(asset), std::move(*by_clip), o)
                          : std::make_unique<search::BackgroundSearch>(std::move(asset), o);
}

void App::cancel_evolve_toward() {
    if (!toward_job_ || toward_job_->cancelling()) return;
    toward_cancel_asked_ = glfwGetTime();
    toward_job_->cancel();
}

void App::poll_toward() {
    if (!toward_job_ || !toward_job_->finished()) return;
    const search::SearchResult& r = toward_job_->result();
    ++last_toward_.count;
    last_toward_.target = toward_name_;
    last_toward_.evaluations = r.evaluations;
    last_toward_.start = r.start;
    last_toward_.frames_during = frame_ - toward_started_frame_;
    last_toward_.cancel_ms = 0;
    if (!toward_job_->error().empty()) {
        last_toward_.outcome = "failed";
        error("evolve toward failed: " + toward_job_->error());
    } else if (r.cancelled) {
        last_toward_.outcome = "cancelled";
        last_toward_.cancel_ms = static_cast<int>(std::lround(1000.0 * (glfwGetTime() - toward_cancel_asked_)));
        info("Evolve toward cancelled: nothing changed");
    } else if (const std::string err = session_.enter_search(r, toward_name_); !err.empty()) {
        last_toward_.outcome = "failed";
        error(err);
    } else {
        last_toward_.outcome = "entered";
        mode_ = Mode::Grid;  // the nine are the news
        char text[256];
        std::snprintf(text, sizeof text,
                      "Nine toward %s, the closest first (distance %.3f from %.3f at the start, noise floor %.3f; "
                      "%zu tried): Ctrl+Z goes back",
                      toward_name_.c_str(), r.best, r.start, r.floor, r.evaluations);
        info(text);
    }
    toward_job_.reset();
}

}  // namespace neatfx::app
