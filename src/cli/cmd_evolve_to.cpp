// `neatfx evolve-to TARGET [--seconds S | --evaluations N] [--seed S] [--camera Y,P,D] [--json] -o DIR`: the
// search toward a target effect or a reference clip (search/target_search.h, clip/target.h);
// writes the nine closest candidates that differ from each other, closest first. A bad target
// or budget writes nothing.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "evo/variation.h"
#include "cli/effect_cli_util.h"
#include "cli/search_cli_util.h"
#include "clip/clip.h"
#include "clip/target.h"
#include "neat/random.h"
#include "search/target_search.h"

namespace neatfx::cli {

namespace {

struct EvolveToOptions {
    std::string target, dir;
    std::string cls = "generic";  ///< the candidates' class for a clip target
    std::string camera;           ///< a clip target's camera "yaw,pitch,dist"; "": auto-framed
    std::optional<uint64_t> seed;
    std::optional<double> seconds;
    std::optional<size_t> evaluations;
    size_t threads = 0;
    bool json = false;
    search::SearchOptions tuning;  ///< population, strength spread, refinement share
};

int fail(const std::string& why) {
    std::fprintf(stderr, "neatfx evolve-to: %s\n", why.c_str());
    return 1;
}

int run_evolve_to(const EvolveToOptions& o) {
    search::SearchOptions so = o.tuning;
    so.seed = seed_or_fresh(o.seed);
    so.evaluations = o.evaluations.value_or(0);
    so.seconds = o.seconds.value_or(o.evaluations ? 0.0 : 10.0);
    if (std::string err = search::validate_search(so); !err.empty()) return fail(err);
    std::error_code ec;
    if (std::filesystem::exists(o.dir, ec) && !std::filesystem::is_directory(o.dir, ec))
        return fail(o.dir + ": exists and is not a folder");
    std::string camera_error;
    const std::optional<render::CameraPose> camera = clip::target_camera(o.target, o.camera, "--camera", &camera_error);
    if (!camera_error.empty()) return fail(camera_error);
    evo::EffectAsset target;
    std::optional<clip::ClipTarget> clip_target;
    search::TargetDistance by_clip;
    try {
        if (clip::is_clip_path(o.target)) {
            clip_target = clip::clip_target(clip::read_clip(o.target));
            clip_target->splat.camera = camera;  // the clip's own camera, when the designer knows it
            // The candidates' class and default settings: the editor's reset of one of the class
            // is the template the search breeds from (its class and designer-fixed settings).
            const fx::EffectClass cls = *fx::class_from_name(o.cls);
            target = evo::editor_reset(cls, fx::default_settings(cls), evo::BreedSettings{}, 1, so.seed)[0];
            by_clip.distance = [&](const fx::CheckedEffect& e) { return clip::clip_distance(*clip_target, e); };
            by_clip.floor = clip::kNoiseFloor;
        } else {
            target = io::load_effect(o.target);
        }
    } catch (const io::EffectFileError& e) {
        return fail(e.what());
    } catch (const clip::ClipError& e) {
        return fail(e.what());
    }
    net::ThreadPool pool(o.threads);
    search::SearchResult r;
    try {
        r = clip_target ? search::search_toward(target, by_clip, so, &pool) : search::search_toward(target, so, &pool);
    } catch (const std::exception& e) {  // a bug in breeding (evo/ says so), never a bad input
        return fail(e.what());
    }
    if (r.candidates.empty()) return fail("no candidate could be evaluated");
    std::filesystem::create_directories(o.dir, ec);
    if (ec) return fail("cannot create " + o.dir + ": " + ec.message());
    for (size_t k = 0; k < r.candidates.size(); ++k) {
        const auto out = std::filesystem::path(o.dir) / ("candidate_" + std::to_string(k + 1) + ".neatfx");
        if (int rc = save_and_report(out.string(), r.candidates[k].asset, so.seed); rc != 0) return rc;
    }
    const double closed = search::closed_share(r.start, r.best, r.floor);
    if (o.json) {
        nlohmann::ordered_json j;
        j["target"] = o.target;
        j["floor"] = r.floor;
        j["start"] = r.start;
        j["best"] = r.best;
        j["closed"] = closed;
        j["evaluations"] = r.evaluations;
        j["seconds"] = r.seconds;
        std::printf("%s\n", j.dump().c_str());
    } else {
        std::printf("target %s: noise floor %.3f; closest of the first nine %.3f, closest found %.3f "
                    "(closed %.2f of the way) in %zu evaluations, %.1f s (seed %llu)\n",
                    o.target.c_str(), r.floor, r.start, r.best, closed, r.evaluations, r.seconds,
                    static_cast<unsigned long long>(so.seed));
    }
    return 0;
}

}  // namespace

void register_evolve_to(CLI::App& app) {
    auto o = std::make_shared<EvolveToOptions>();
    auto* cmd = app.add_subcommand("evolve-to", "Search for effects close to a target effect");
    cmd->add_option("target", o->target,
                    "The effect (.neatfx) or reference clip (.gif, a flipbook .png with its .json, a folder of .png frames)")
        ->required();
    cmd->add_option("--class", o->cls, "Class of the candidates for a clip target")
        ->capture_default_str()
        ->check(CLI::IsMember({"generic", "beam", "plane", "trail"}));
    auto* sec = cmd->add_option("--seconds", o->seconds, "Time budget in seconds (default 10)");
    cmd->add_option("--evaluations", o->evaluations,
                    "Budget in candidate evaluations: the same seed gives the same result on any machine")
        ->excludes(sec);
    cmd->add_option("--seed", o->seed, "Seed (default: a fresh one, printed)");
    cmd->add_option("--threads", o->threads, "Threads, the caller included (default: one per core)")
        ->check(CLI::Range(0, 256));
    cmd->add_option("--camera", o->camera,
                    "The clip's orbit camera yaw,pitch,dist (degrees, degrees, units; default: auto-framed, as neatfx render)");
    add_search_tuning(*cmd, o->tuning);
    cmd->add_flag("--json", o->json, "End with one JSON line: target, floor, start, best, closed, evaluations, seconds");
    cmd->add_option("-o,--output", o->dir, "Output folder (candidate_1.neatfx ... candidate_9.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_evolve_to(*o)); });
}

}  // namespace neatfx::cli
