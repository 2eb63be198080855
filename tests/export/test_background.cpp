// BackgroundExport: it runs to the end and reports it, cancel() stops it before the next frame
// with nothing written, and destroying a running one cancels and joins. The worker is held at a
// known frame through the observer, so no test depends on how fast anything runs.
#include <atomic>
#include <memory>
#include <thread>

#include "export/background.h"
#include "export_test_util.h"

namespace neatfx::exports::test {
namespace {

TEST(BackgroundExport, RunsToTheEndAndReportsTheLastProgress) {
    const auto dir = scratch_dir();
    BackgroundExport job(small_request(Kind::Gif, dir, "anim.gif"), test_effect());
    job.wait();
    ASSERT_TRUE(job.finished());
    EXPECT_TRUE(job.result().ok()) << job.result().error;
    const Status st = job.status();
    EXPECT_EQ(st.phase, Phase::Writing);
    EXPECT_EQ(st.done, 1);
    EXPECT_EQ(st.total, 1);
    EXPECT_EQ(gif_frames(dir / "anim.gif"), 5);
}

TEST(BackgroundExport, CancelStopsItBeforeTheNextFrameAndWritesNothing) {
    const auto dir = scratch_dir();
    std::atomic<bool> reached{false}, cancelled{false};
    int frames_after_cancel = 0;
    // The worker waits at its second frame until the test has cancelled.
    BackgroundExport job(small_request(Kind::Gif, dir, "anim.gif"), test_effect(), [&](Phase p, int d, int) {
        if (p == Phase::Rendering && d == 2) {
            reached.store(true);
            reached.notify_all();
            cancelled.wait(false);
        }
        if (cancelled.load() && p == Phase::Rendering && d > 2) ++frames_after_cancel;
    });
    reached.wait(false);
    EXPECT_FALSE(job.finished());
    job.cancel();
    EXPECT_TRUE(job.cancelling());
    cancelled.store(true);
    cancelled.notify_all();
    job.wait();
    EXPECT_TRUE(job.result().cancelled) << job.result().error;
    EXPECT_EQ(frames_after_cancel, 0);
    EXPECT_EQ(job.status().phase, Phase::Rendering);
    EXPECT_EQ(job.status().done, 2);
    EXPECT_TRUE(entries(dir).empty());
}

TEST(BackgroundExport, DestroyingARunningExportCancelsItAndJoins) {
    const auto dir = scratch_dir();
    std::atomic<BackgroundExport*> self{nullptr};
    std::atomic<int> last_frame{0};
    auto job = std::make_unique<BackgroundExport>(
        small_request(Kind::Flipbook, dir, "sheet.png"), test_effect(), [&](Phase p, int d, int) {
            if (p != Phase::Rendering) return;
            last_frame.store(d);
            last_frame.notify_all();
            if (d != 1) return;
            // Held at the first frame until the destructor has asked for the stop.
            BackgroundExport* j = nullptr;
            while ((j = self.load()) == nullptr) self.wait(nullptr);
            while (!j->cancelling()) std::this_thread::yield();
        });
    self.store(job.get());
    self.notify_all();
    last_frame.wait(0);  // the worker is at its first frame
    job.reset();         // returns only once the worker has ended
    EXPECT_EQ(last_frame.load(), 1);
    EXPECT_TRUE(entries(dir).empty());
}

}  // namespace
}  // namespace neatfx::exports::test
