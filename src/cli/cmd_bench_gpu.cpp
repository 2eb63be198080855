// `neatfx bench gpu`: particle updates per second of the generated GLSL compute step
// (render::GpuSystem) and of the CPU's fx::System on all threads, in the same run, on the same
// effect: the small bench genome, every particle alive (one burst of N that lives an hour); and
// frames per second of a step plus its draw into a 512x512 target, the GPU's from its buffer.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "fx/system.h"
#include "io/genome_json.h"
#include "net/thread_pool.h"
#include "render/gl_context.h"
#include "render/gpu_system.h"
#include "render/render_target.h"
#include "render/renderer.h"
#include "research/sim_bench_setup.h"

#ifndef NEATFX_SOURCE_DIR
#define NEATFX_SOURCE_DIR "."
#endif

namespace neatfx::cli {

namespace {

struct BenchGpuOptions {
    bool json = false;
    std::vector<size_t> particles = {100000, 1000000, 4000000};
    double seconds = 1.0;  ///< measuring time per figure, at least one step
    std::string genomes = std::string(NEATFX_SOURCE_DIR) + "/bench/genomes";
};

struct Row {
    size_t particles = 0;
    double gpu_per_s = 0, cpu_per_s = 0;
    size_t gpu_steps = 0, cpu_steps = 0;
    double gpu_frames_per_s = 0, cpu_frames_per_s = 0;  ///< a step and its draw
};

constexpr int kFramePixels = 512;  ///< the drawn frames' side

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Frames per second of `frame()` (a step and its draw): `frames` of them, or with frames 0 as many
/// as `seconds` takes (at least one), whose count is written back so the other path runs as many
/// from the same state.
template <class Frame>
double frames_per_s(double seconds, size_t& frames, Frame frame) {
    const auto t0 = Clock::now();
    const size_t want = frames;
    size_t n = 0;
    do {
        frame();
        render::finish_gl();
        ++n;
    } while (want != 0 ? n < want : since(t0) < seconds);
    frames = n;
    return double(n) / since(t0);
}

/// The bench effect with every one of n particles born in the first step.
fx::CheckedEffect burst_effect(const neat::Genome& g, size_t n) {
    fx::Effect e;  // research::bench_effect's generic effect, less its stream and trail budget
    e.cls = fx::EffectClass::Generic;
    e.settings = fx::default_settings(e.cls);
    e.settings.shape = fx::Shape::Sphere;
    e.settings.shape_size = {1.0f, 1.0f, 1.0f};
    e.settings.max_particles = static_cast<uint32_t>(n);
    e.settings.emission_rate = 0.0f;
    e.settings.burst_count = static_cast<uint32_t>(n);
    e.settings.burst_interval = 0.0f;
    e.settings.ttl_min = e.settings.ttl_max = 3600.0f;  // none dies while measured
    e.settings.trail_length = 1;  // generic: unused, but max_particles * trail_length is capped
    e.genome = research::fit_bench_genome(g, e.cls);
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

int run(const BenchGpuOptions& o) {
    constexpr const char* kCmd = "neatfx bench gpu";
    std::string error;
    auto context = render::create_headless_context(&error);
    if (!context) return std::fprintf(stderr, "%s: no OpenGL context: %s\n", kCmd, error.c_str()), 1;
    const neat::Genome small = io::load_genome(std::filesystem::path(o.genomes) / "small.json");
    net::ThreadPool pool(0);
    auto renderer = render::Renderer::create(&error);
    auto target = render::RenderTarget::create(kFramePixels, kFramePixels, 0, &error);
    if (!renderer || !target) return std::fprintf(stderr, "%s: %s\n", kCmd, error.c_str()), 1;
    render::OrbitCamera camera;
    camera.distance = 30.0f;  // far: particles of a few pixels, so the draw measures the data path, not fill
    const render::RenderStyle style;
    const auto draw = [&](const auto& system) {
        target->bind();
        renderer->clear({0.0f, 0.0f, 0.0f, 1.0f});
        renderer->draw(system, camera, style, kFramePixels, kFramePixels);
        render::RenderTarget::unbind();
    };
    std::vector<Row> rows;
    for (const size_t n : o.particles) {
        const fx::CheckedEffect effect = burst_effect(small, n);
        Row r;
        r.particles = n;
        auto gpu = render::GpuSystem::create(effect, 1, &error);
        if (!gpu) return std::fprintf(stderr, "%s: %s\n", kCmd, error.c_str()), 1;
        gpu->step_fixed();  // the burst
        render::finish_gl();
        auto t0 = Clock::now();
        do {
            gpu->step_fixed();
            render::finish_gl();
            ++r.gpu_steps;
        } while (since(t0) < o.seconds);
        r.gpu_per_s = double(n) * double(r.gpu_steps) / since(t0);
        // Frames from the same state on both paths: new systems, the burst and a second of steps.
        const uint64_t warm = 60;
        size_t frames = 0;
        gpu = render::GpuSystem::create(effect, 1, &error);
        if (!gpu) return std::fprintf(stderr, "%s: %s\n", kCmd, error.c_str()), 1;
        while (gpu->steps() < warm) gpu->step_fixed();
        r.gpu_frames_per_s = frames_per_s(o.seconds, frames, [&] {
            gpu->step_fixed();
            draw(*gpu);
        });
        gpu.reset();
        fx::System cpu(effect, 1);
        cpu.step_fixed(&pool);
        double updates = 0;
        t0 = Clock::now();
        do {
            updates += double(cpu.element_count());
            cpu.step_fixed(&pool);
            ++r.cpu_steps;
        } while (since(t0) < o.seconds);
        r.cpu_per_s = updates / since(t0);
        cpu.restart(1);
        while (cpu.steps() < warm) cpu.step_fixed(&pool);
        r.cpu_frames_per_s = frames_per_s(o.seconds, frames, [&] {
            cpu.step_fixed(&pool);
            draw(cpu);
        });
        rows.push_back(r);
    }
    if (o.json) {
        nlohmann::json results = nlohmann::json::array();
        for (const Row& r : rows)
            results.push_back({{"particles", r.particles}, {"gpu_updates_per_s", r.gpu_per_s},
                               {"cpu_updates_per_s", r.cpu_per_s}, {"gpu_steps", r.gpu_steps},
                               {"cpu_steps", r.cpu_steps}, {"gpu_frames_per_s", r.gpu_frames_per_s},
                               {"cpu_frames_per_s", r.cpu_frames_per_s}});
        const nlohmann::json doc = {{"benchmark", "gpu"},        {"device", context->description()},
                                    {"cpu_threads", pool.size()}, {"fixed_step_s", fx::kFixedStep},
                                    {"frame_pixels", kFramePixels},
                                    {"results", results}};
        std::printf("%s\n", doc.dump(2).c_str());
        return 0;
    }
    std::printf("%s: %s; CPU on %zu threads; small genome, every particle alive\n", kCmd,
                context->description().c_str(), pool.size());
    std::printf("%10s %14s %14s %16s %16s\n", "particles", "GPU M/s", "CPU M/s", "GPU frames/s", "CPU frames/s");
    for (const Row& r : rows)
        std::printf("%10zu %14.1f %14.1f %16.2f %16.2f\n", r.particles, r.gpu_per_s / 1e6, r.cpu_per_s / 1e6,
                    r.gpu_frames_per_s, r.cpu_frames_per_s);
    std::printf("frames: one step and its draw into %dx%d (the GPU's straight from its buffer)\n", kFramePixels,
                kFramePixels);
    return 0;
}

}  // namespace

void register_bench_gpu(CLI::App& bench) {
    auto o = std::make_shared<BenchGpuOptions>();
    CLI::App* cmd = bench.add_subcommand("gpu", "Particle updates/s and frames/s (step + draw) of the GPU path and of the CPU, same run");
    cmd->add_flag("--json", o->json, "Print one JSON object instead of a table");
    cmd->add_option("--particles", o->particles, "Particle counts, comma-separated")
        ->delimiter(',')
        ->capture_default_str()
        ->check(CLI::Range(1, 4000000));
    cmd->add_option("--seconds", o->seconds, "Measuring time per figure")->check(CLI::Range(0.0, 60.0))->capture_default_str();
    cmd->add_option("--genomes", o->genomes, "Folder with small.json")->capture_default_str();
    cmd->callback([o] {
        int rc = 1;
        try {
            rc = run(*o);
        } catch (const std::exception& e) {  // a bad genome file, an effect that fails its check
            std::fprintf(stderr, "neatfx bench gpu: %s\n", e.what());
        }
        throw CLI::RuntimeError(rc);
    });
}

}  // namespace neatfx::cli
