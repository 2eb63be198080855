// `neatfx bench evolve-to [--seeds N] [--evaluations N] [--seconds S] [--clips] [--json]`: the
// search toward each frozen target of bench/targets/ (search/target_search.h), per target the
// share of the way closed to its noise floor, seconds and evaluations, for an evaluation and a
// time budget; with --clips also toward a GIF rendered from each target, judged at effect level.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/search_cli_util.h"
#include "clip/clip.h"
#include "clip/target.h"
#include "evo/descriptor.h"
#include "evo/variation.h"
#include "io/effect_file.h"
#include "render/gif.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "search/target_search.h"

#ifndef NEATFX_SOURCE_DIR
#define NEATFX_SOURCE_DIR "."
#endif

namespace neatfx::cli {

namespace {

struct BenchEvolveToOptions {
    int seeds = 3;
    uint64_t seed = 1;
    size_t evaluations = 3000;
    double seconds = 10.0;
    size_t threads = 0;
    bool json = false;
    bool clips = false;          ///< also search toward a clip rendered from each target
    double clip_seconds = 20.0;  ///< the clip rows' time budget
    search::SearchOptions tuning;  ///< population, strength spread, refinement share
    std::string targets = std::string(NEATFX_SOURCE_DIR) + "/bench/targets";
};

/// The best candidate judged at other simulation seeds than the search saw (3, 4, 5): its mean
/// distance to the target, so a fit to one seed's noise does not count as closing.
double other_seed_distance(const fx::CheckedEffect& best, const evo::Descriptor& target) {
    double sum = 0.0;
    for (uint64_t seed = 3; seed <= 5; ++seed) {
        evo::DescriptorOptions d;
        d.seed = seed;
        sum += evo::descriptor_distance(evo::describe(best, d), target);
    }
    return sum / 3.0;
}

/// The clip a designer would bring of `effect`: 30 frames at 15 fps, 128x128, 3 s in, as `neatfx
/// render --frames 30 --fps 15 --size 128x128` draws them, written as a GIF and read back.
clip::Clip rendered_clip(const fx::CheckedEffect& effect, render::Renderer& renderer, const std::filesystem::path& gif) {
    render::FrameOptions fo;
    fo.width = fo.height = 128;
    std::string error;
    auto off = render::OffscreenEffect::create(effect, fo, renderer, &error);
    if (!off) throw std::runtime_error("cannot render the clip: " + error);
    std::vector<render::Image> frames;
    for (int k = 0; k < 30; ++k) frames.push_back(off->frame_at(3.0 + k / 15.0));
    if (std::string e = render::write_gif(gif, frames, 15.0); !e.empty()) throw std::runtime_error(e);
    return clip::read_clip(gif);
}

/// The closest, at effect level, of the nine random candidates the editor's reset shows (the
/// target's class and designer-fixed settings): where a clip search starts from, judged as the
/// effect rows are.
double nine_random_distance(const evo::EffectAsset& target, const evo::Descriptor& want, uint64_t seed, net::ThreadPool& pool) {
    double best = 1e300;
    for (const evo::EffectAsset& a : evo::editor_reset(target.effect->cls, target.effect->settings, {}, 9, seed, &pool))
        best = std::min(best, evo::descriptor_distance(evo::describe(a.effect), want));
    return best;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Runs {
    std::vector<double> closed, closed_other, seconds, evaluations;
};

nlohmann::ordered_json summary(const Runs& r) {
    const auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (double x : v) s += x;
        return v.empty() ? 0.0 : s / static_cast<double>(v.size());
    };
    return {{"closed", r.closed},
            {"closed_median", median(r.closed)},
            {"closed_min", r.closed.empty() ? 0.0 : *std::min_element(r.closed.begin(), r.closed.end())},
            {"closed_other_seeds_median", median(r.closed_other)},
            {"seconds_mean", mean(r.seconds)},
            {"evaluations_mean", mean(r.evaluations)}};
}

int run_bench_evolve_to(const BenchEvolveToOptions& o) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(o.targets, ec))
        if (e.path().extension() == ".neatfx") files.push_back(e.path());
    if (ec || files.empty()) {
        std::fprintf(stderr, "neatfx bench evolve-to: %s: no .neatfx targets (%s)\n", o.targets.c_str(),
                     ec ? ec.message().c_str() : "empty folder");
        return 1;
    }
    std::sort(files.begin(), files.end());
    net::ThreadPool pool(o.threads);
    const char* modes[] = {"evaluation_budget", "time_budget", "clip_evaluation_budget", "clip_time_budget"};
    const int mode_count = o.clips ? 4 : 2;
    nlohmann::ordered_json per_target = nlohmann::ordered_json::array();
    std::vector<double> medians[4];
    double worst_run[4] = {1e9, 1e9, 1e9, 1e9};
    std::optional<render::HeadlessContext> context;
    std::optional<render::Renderer> renderer;
    const std::filesystem::path clip_dir = std::filesystem::temp_directory_path() / ("neatfx-bench-clips-" + std::to_string(::getpid()));
    if (o.clips) {
        std::string error;
        context = render::create_headless_context(&error);
        if (context) renderer = render::Renderer::create(&error);
        if (!renderer) {
            std::fprintf(stderr, "neatfx bench evolve-to: --clips needs OpenGL to render the clips: %s\n", error.c_str());
            return 1;
        }
        std::filesystem::create_directories(clip_dir, ec);
    }
    for (const auto& file : files) {
        evo::EffectAsset target;
        try {
            target = io::load_effect(file);
        } catch (const io::EffectFileError& e) {
            std::fprintf(stderr, "neatfx bench evolve-to: %s\n", e.what());
            return 1;
        }
        const evo::Descriptor want = evo::describe(target.effect);
        nlohmann::ordered_json t = {{"name", file.stem().string()},
                                    {"class", std::string(fx::class_name(target.effect->cls))}};
        std::optional<clip::ClipTarget> clip_target;
        search::TargetDistance by_clip;
        if (o.clips) {
            try {
                clip_target = clip::clip_target(rendered_clip(target.effect, *renderer, clip_dir / (file.stem().string() + ".gif")));
            } catch (const std::exception& e) {
                std::fprintf(stderr, "neatfx bench evolve-to: %s: %s\n", file.string().c_str(), e.what());
                return 1;
            }
            by_clip.distance = [&](const fx::CheckedEffect& e) { return clip::clip_distance(*clip_target, e); };
            by_clip.floor = clip::kNoiseFloor;
        }
        const double effect_floor = std::max(evo::noise_floor(target.effect), 1e-3);
        for (int m = 0; m < mode_count; ++m) {
            const bool by_time = m % 2 == 1, from_clip = m >= 2;
            Runs runs;
            double floor = 0.0;
            for (int k = 0; k < o.seeds; ++k) {
                search::SearchOptions so = o.tuning;
                so.seed = o.seed + static_cast<uint64_t>(k);
                so.evaluations = by_time ? 0 : o.evaluations;
                so.seconds = by_time ? (from_clip ? o.clip_seconds : o.seconds) : 0.0;
                search::SearchResult r;
                try {
                    r = from_clip ? search::search_toward(target, by_clip, so, &pool) : search::search_toward(target, so, &pool);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "neatfx bench evolve-to: %s\n", e.what());
                    return 1;
                }
                if (from_clip && !r.candidates.empty()) {
                    // Judged at effect level against the effect that made the clip, from the nine
                    // random candidates a reset shows.
                    r.start = nine_random_distance(target, want, so.seed, pool);
                    r.best = evo::descriptor_distance(evo::describe(r.candidates[0].asset.effect), want);
                    r.floor = effect_floor;
                }
                floor = r.floor;
                runs.closed.push_back(search::closed_share(r.start, r.best, r.floor));
                const double other = r.candidates.empty() ? r.start : other_seed_distance(r.candidates[0].asset.effect, want);
                runs.closed_other.push_back(search::closed_share(r.start, other, r.floor));
                runs.seconds.push_back(r.seconds);
                runs.evaluations.push_back(static_cast<double>(r.evaluations));
                worst_run[m] = std::min(worst_run[m], runs.closed.back());
                if (!o.json)
                    std::fprintf(stderr, "%-10s %-17s seed %llu: closed %.2f (other seeds %.2f), %.1f s, %zu evaluations\n",
                                 file.stem().string().c_str(), modes[m], static_cast<unsigned long long>(so.seed),
                                 runs.closed.back(), runs.closed_other.back(), r.seconds, r.evaluations);
            }
            t[from_clip ? "effect_floor" : "floor"] = floor;
            t[modes[m]] = summary(runs);
            medians[m].push_back(median(runs.closed));
        }
        per_target.push_back(t);
    }
    if (o.clips) std::filesystem::remove_all(clip_dir, ec);
    nlohmann::ordered_json out = {{"evaluations", o.evaluations}, {"seconds", o.seconds}, {"seeds", o.seeds},
                                  {"first_seed", o.seed}, {"threads", pool.size()}, {"targets", per_target}};
    if (o.clips) out["clip_seconds"] = o.clip_seconds;
    for (int m = 0; m < mode_count; ++m)
        out["overall"][modes[m]] = {{"median_of_target_medians", median(medians[m])},
                                    {"worst_target_median", *std::min_element(medians[m].begin(), medians[m].end())},
                                    {"worst_run", worst_run[m]}};
    if (o.json) {
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("closed share (median over %d seeds): %zu evaluations | %.0f s", o.seeds, o.evaluations, o.seconds);
    if (o.clips) std::printf(" | clip, %zu evaluations | clip, %.0f s", o.evaluations, o.clip_seconds);
    std::printf("\n");
    for (size_t i = 0; i < per_target.size(); ++i) {
        std::printf("%-10s %-8s", per_target[i]["name"].get<std::string>().c_str(), per_target[i]["class"].get<std::string>().c_str());
        for (int m = 0; m < mode_count; ++m) std::printf(" %s%6.2f", m ? "| " : "", medians[m][i]);
        std::printf("\n");
    }
    for (int m = 0; m < mode_count; ++m)
        std::printf("%s: median %.2f, worst target %.2f, worst run %.2f\n", modes[m], median(medians[m]),
                    *std::min_element(medians[m].begin(), medians[m].end()), worst_run[m]);
    return 0;
}

}  // namespace

void register_bench_evolve_to(CLI::App& bench) {
    auto o = std::make_shared<BenchEvolveToOptions>();
    CLI::App* cmd = bench.add_subcommand("evolve-to", "The search toward each frozen target: closed share, seconds, evaluations");
    cmd->add_option("--seeds", o->seeds, "Runs per target and budget")->check(CLI::Range(1, 1000));
    cmd->add_option("--seed", o->seed, "Seed of the first run");
    cmd->add_option("--evaluations", o->evaluations, "The evaluation budget")->check(CLI::Range(size_t{9}, search::kMaxEvaluations));
    cmd->add_option("--seconds", o->seconds, "The time budget")->check(CLI::Range(0.1, search::kMaxSeconds));
    cmd->add_option("--threads", o->threads, "Threads, the caller included (default: one per core)")->check(CLI::Range(0, 256));
    cmd->add_option("--targets", o->targets, "Folder of the target files")->capture_default_str();
    cmd->add_flag("--clips", o->clips, "Also search toward a GIF rendered from each target (OpenGL), judged at effect level");
    cmd->add_option("--clip-seconds", o->clip_seconds, "The clip rows' time budget")->check(CLI::Range(0.1, search::kMaxSeconds));
    add_search_tuning(*cmd, o->tuning);
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->callback([o] { throw CLI::RuntimeError(run_bench_evolve_to(*o)); });
}

}  // namespace neatfx::cli
