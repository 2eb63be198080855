// run_export: the three kinds write what they promise (and the same pixels as a render on this
// thread), progress counts are real and in order, a cancelled export writes nothing, files get
// 0666 less the umask, and an export on a worker runs beside a context held by another thread.
#include <stop_token>
#include <thread>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "export_test_util.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/offscreen.h"
#include "render/renderer.h"

namespace neatfx::exports::test {
namespace {

using Event = std::tuple<Phase, int, int>;

std::vector<Event> run_recording(const Request& r, Result* result, std::stop_token cancel = {}) {
    std::vector<Event> events;
    *result = run_export(r, test_effect(), [&](Phase p, int d, int t) { events.emplace_back(p, d, t); }, cancel);
    return events;
}

/// Checks the promise of ProgressFn: phases in order, each from 0 to its total by ones.
void expect_well_formed(const std::vector<Event>& events, const std::vector<Event>& phase_totals) {
    std::vector<Event> seen;  // (phase, total, last done) per phase, in order
    for (const auto& [phase, done, total] : events) {
        if (seen.empty() || std::get<0>(seen.back()) != phase) {
            if (!seen.empty()) {
                EXPECT_LT(int(std::get<0>(seen.back())), int(phase)) << "phases out of order";
            }
            EXPECT_EQ(done, 0) << phase_name(phase) << " does not start at 0";
            seen.emplace_back(phase, total, done);
            continue;
        }
        auto& [p, t, last] = seen.back();
        EXPECT_EQ(total, t) << phase_name(phase) << ": the total changed";
        EXPECT_EQ(done, last + 1) << phase_name(phase) << ": not rising by one";
        last = done;
    }
    ASSERT_EQ(seen.size(), phase_totals.size());
    for (size_t i = 0; i < seen.size(); ++i) {
        EXPECT_EQ(std::get<0>(seen[i]), std::get<0>(phase_totals[i]));
        EXPECT_EQ(std::get<1>(seen[i]), std::get<2>(phase_totals[i])) << phase_name(std::get<0>(seen[i]));
        EXPECT_EQ(std::get<2>(seen[i]), std::get<1>(seen[i])) << phase_name(std::get<0>(seen[i])) << " does not end at its total";
    }
}

TEST(Export, GifProgressCountsFramesRenderedThenEncodedThenTheFile) {
    const auto dir = scratch_dir();
    Request r = small_request(Kind::Gif, dir, "anim.gif");
    r.frames = 12;
    Result result;
    const auto events = run_recording(r, &result);
    ASSERT_TRUE(result.ok()) << result.error;
    expect_well_formed(events, {{Phase::Rendering, 0, 12}, {Phase::Encoding, 0, 12}, {Phase::Writing, 0, 1}});
    EXPECT_EQ(events.back(), Event(Phase::Writing, 1, 1));
    EXPECT_EQ(events.size(), 13u + 13u + 2u);
    EXPECT_EQ(progress_text(Kind::Gif, Phase::Encoding, 3, 12), "encoding frame 3 / 12");
}

TEST(Export, PngAndFlipbookProgressCountTheirFramesAndFiles) {
    const auto dir = scratch_dir();
    Result result;
    auto events = run_recording(small_request(Kind::Png, dir, "still.png"), &result);
    ASSERT_TRUE(result.ok()) << result.error;
    expect_well_formed(events, {{Phase::Rendering, 0, 1}, {Phase::Encoding, 0, 1}, {Phase::Writing, 0, 1}});
    events = run_recording(small_request(Kind::Flipbook, dir, "sheet.png"), &result);
    ASSERT_TRUE(result.ok()) << result.error;
    expect_well_formed(events, {{Phase::Rendering, 0, 6}, {Phase::Encoding, 0, 1}, {Phase::Writing, 0, 2}});
}

TEST(Export, PngIsTheRenderAtTheWarmupTime) {
    const auto dir = scratch_dir();
    const Request r = small_request(Kind::Png, dir, "still.png");
    const Result result = run_export(r, test_effect());
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_EQ(entries(dir), (std::set<std::string>{"still.png"}));
    auto written = render::read_image(r.output);
    ASSERT_TRUE(written);
    // The same frame rendered here, on a context of this test's own.
    std::string error;
    auto context = render::create_headless_context(&error);
    ASSERT_TRUE(context) << error;
    auto renderer = render::Renderer::create(&error);
    ASSERT_TRUE(renderer) << error;
    auto view = render::OffscreenEffect::create(test_effect(), r.frame, *renderer, &error);
    ASSERT_TRUE(view) << error;
    const render::Image here = view->frame_at(r.flipbook.warmup);
    EXPECT_LE(render::compare_images(*written, here).max, 1);
    EXPECT_GT(render::mean_brightness(here), 0.5);  // not an empty picture
}

TEST(Export, GifAndFlipbookWriteWhatTheyPromise) {
    const auto dir = scratch_dir();
    Result result = run_export(small_request(Kind::Gif, dir, "anim.gif"), test_effect());
    ASSERT_TRUE(result.ok()) << result.error;
    int w = 0, h = 0;
    EXPECT_EQ(gif_frames(dir / "anim.gif", &w, &h), 5);
    EXPECT_EQ(w, 48);
    EXPECT_EQ(h, 48);

    Request fb = small_request(Kind::Flipbook, dir, "sheet.png");
    fb.flipbook.loop = true;
    result = run_export(fb, test_effect());
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_EQ(entries(dir), (std::set<std::string>{"anim.gif", "sheet.png", "sheet.json"}));
    auto sheet = render::read_image(dir / "sheet.png");
    ASSERT_TRUE(sheet);
    EXPECT_EQ(sheet->width, 72);
    EXPECT_EQ(sheet->height, 48);
    const auto json = nlohmann::json::parse(read_bytes(dir / "sheet.json"));
    EXPECT_EQ(json["image"], "sheet.png");
    EXPECT_EQ(json["frames"], 6);
    EXPECT_EQ(json["grid"]["columns"], 3);
    EXPECT_EQ(json["grid"]["rows"], 2);
    EXPECT_EQ(json["cell"]["width"], 24);
    EXPECT_EQ(json["loop"], true);
}

/// Cancels when the export reports (phase, done): no further frame may be made, no file may
/// change, none may appear.
void expect_cancel_writes_nothing(Kind kind, const std::string& name, Phase phase, int done) {
    const auto dir = scratch_dir();
    const Request r = small_request(kind, dir, name);
    write_bytes(r.output, "the old file");
    if (kind == Kind::Flipbook) write_bytes(sidecar_path(r.output), "the old sidecar");
    const auto before = entries(dir);
    std::stop_source stop;
    bool reached = false;
    int steps_after = 0;  // frames rendered or encoded after the stop request
    const Result result = run_export(r, test_effect(), [&](Phase p, int d, int) {
        if (reached && d > 0) ++steps_after;
        if (p == phase && d == done) {
            reached = true;
            stop.request_stop();
        }
        EXPECT_NE(p, Phase::Writing) << "a cancelled export began writing";
    }, stop.get_token());
    ASSERT_TRUE(reached) << "never reported " << phase_name(phase) << " " << done;
    EXPECT_EQ(steps_after, 0) << name << ": went on after the stop request";
    EXPECT_TRUE(result.cancelled) << name << ": " << result.error;
    EXPECT_EQ(result.error, "");
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(entries(dir), before) << name << ": a file appeared or went";
    EXPECT_EQ(read_bytes(r.output), "the old file");
    if (kind == Kind::Flipbook) {
        EXPECT_EQ(read_bytes(sidecar_path(r.output)), "the old sidecar");
    }
}

TEST(Export, CancelledWhileRenderingWritesNothingAndKeepsTheOldFile) {
    expect_cancel_writes_nothing(Kind::Gif, "anim.gif", Phase::Rendering, 2);
    expect_cancel_writes_nothing(Kind::Flipbook, "sheet.png", Phase::Rendering, 3);
    expect_cancel_writes_nothing(Kind::Png, "still.png", Phase::Rendering, 0);
}

TEST(Export, CancelledWhileEncodingWritesNothing) {
    expect_cancel_writes_nothing(Kind::Gif, "anim.gif", Phase::Encoding, 2);
    expect_cancel_writes_nothing(Kind::Flipbook, "sheet.png", Phase::Encoding, 1);
    expect_cancel_writes_nothing(Kind::Png, "still.png", Phase::Encoding, 1);
}

TEST(Export, CancelledBeforeItStartsRendersNoFrame) {
    const auto dir = scratch_dir();
    std::stop_source stop;
    stop.request_stop();
    int frames = 0;
    const Result result = run_export(small_request(Kind::Gif, dir, "anim.gif"), test_effect(),
                                     [&](Phase p, int d, int) { frames += p == Phase::Rendering && d > 0; },
                                     stop.get_token());
    EXPECT_TRUE(result.cancelled);
    EXPECT_EQ(frames, 0);
    EXPECT_TRUE(entries(dir).empty());
}

/// Exports all three kinds under `mask`; every file written must have `mode`.
void expect_modes(mode_t mask, int mode) {
    const auto dir = scratch_dir();
    const ScopedUmask scoped(mask);
    for (const auto& [kind, name] : {std::pair{Kind::Png, "still.png"}, std::pair{Kind::Gif, "anim.gif"},
                                     std::pair{Kind::Flipbook, "sheet.png"}}) {
        const Request r = small_request(kind, dir, name);
        write_bytes(r.output, "an old file with another mode");
        std::filesystem::permissions(r.output, std::filesystem::perms(0640));
        const Result result = run_export(r, test_effect());
        ASSERT_TRUE(result.ok()) << result.error;
    }
    EXPECT_EQ(entries(dir), (std::set<std::string>{"still.png", "anim.gif", "sheet.png", "sheet.json"}));
    for (const std::string name : {"still.png", "anim.gif", "sheet.png", "sheet.json"}) {
        EXPECT_EQ(mode_of(dir / name), mode) << name << " under umask 0" << std::oct << mask;
    }
}

TEST(Export, FilesGet0644UnderUmask022) { expect_modes(022, 0644); }
TEST(Export, FilesGet0600UnderUmask077) { expect_modes(077, 0600); }

TEST(Export, RunsOnAWorkerWhileThisThreadHoldsItsOwnContext) {
    const auto dir = scratch_dir();
    std::string error;
    auto context = render::create_headless_context(&error);
    ASSERT_TRUE(context) << error;
    auto renderer = render::Renderer::create(&error);
    ASSERT_TRUE(renderer) << error;
    Request r = small_request(Kind::Png, dir, "still.png");
    auto view = render::OffscreenEffect::create(test_effect(), r.frame, *renderer, &error);
    ASSERT_TRUE(view) << error;
    const render::Image before = view->frame_at(r.flipbook.warmup);

    // Two exports on two workers at once, each in its own context, while this one stays current.
    Request gif = small_request(Kind::Gif, dir, "anim.gif");
    Result png_result, gif_result;
    {
        std::jthread a([&] { png_result = run_export(r, test_effect()); });
        std::jthread b([&] { gif_result = run_export(gif, test_effect()); });
    }
    ASSERT_TRUE(png_result.ok()) << png_result.error;
    ASSERT_TRUE(gif_result.ok()) << gif_result.error;
    EXPECT_EQ(gif_frames(gif.output), 5);
    auto written = render::read_image(r.output);
    ASSERT_TRUE(written);
    EXPECT_LE(render::compare_images(*written, before).max, 1);

    // This thread's context still draws: the same frame again, from a rebuilt system.
    const render::Image after = view->frame_at(r.flipbook.warmup + 0.5);
    const render::Image again = view->frame_at(r.flipbook.warmup);
    EXPECT_EQ(render::compare_images(again, before).max, 0);
    EXPECT_GT(render::compare_images(after, before).max, 0);  // it really drew anew
}

TEST(Export, RefusesBadRequestsBeforeRendering) {
    const auto dir = scratch_dir();
    Request r = small_request(Kind::Gif, dir, "anim.gif");
    r.frames = 0;
    EXPECT_NE(check_request(r).find("frames"), std::string::npos);
    r.frames = 5;
    r.flipbook.fps = 60.0;
    EXPECT_NE(check_request(r).find("fps"), std::string::npos);
    r.flipbook.fps = 20.0;
    r.frame.width = 8000, r.frame.height = 8000, r.frames = 10;
    EXPECT_NE(check_request(r).find("2 GiB"), std::string::npos);
    Request fb = small_request(Kind::Flipbook, dir, "sheet.png");
    fb.flipbook.columns = 0;
    EXPECT_NE(check_request(fb).find("grid"), std::string::npos);
    fb.flipbook.columns = 3;
    fb.output = dir / "sheet.json";
    EXPECT_NE(check_request(fb), "");
    Request none = small_request(Kind::Png, dir, "");
    const Result result = run_export(none, test_effect());
    EXPECT_NE(result.error, "");
    EXPECT_TRUE(entries(dir).empty());
}

}  // namespace
}  // namespace neatfx::exports::test
