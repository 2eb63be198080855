// An export running on a worker thread of its own (run_export, with its own headless context),
// so a window keeps drawing: start it, read its progress from any thread, cancel it. The
// destructor cancels and joins: an editor closing mid-export waits for one frame (or the writes).
#pragma once

#include <atomic>
#include <mutex>
#include <thread>

#include "export/export.h"

namespace neatfx::exports {

/// What a running export last reported.
struct Status {
    Phase phase = Phase::Rendering;
    int done = 0;   ///< of total, in phase
    int total = 0;  ///< 0 until the first report
};

class BackgroundExport {
public:
    /// Starts `request` on a new thread over a copy of `effect`. `observer`, when given, is
    /// called on that thread after each progress report (e.g. to wake an idle UI loop).
    BackgroundExport(Request request, const fx::CheckedEffect& effect, ProgressFn observer = {});
    /// Requests the stop and joins the thread (an export already writing completes first).
    ~BackgroundExport();
    BackgroundExport(const BackgroundExport&) = delete;
    BackgroundExport& operator=(const BackgroundExport&) = delete;

    /// Asks the export to stop before its next frame; it then ends with result().cancelled.
    void cancel();
    /// True once cancel() was called.
    bool cancelling() const;
    /// The last progress report (any thread).
    Status status() const;
    /// True once the export has ended (done, failed or cancelled); result() is then final.
    bool finished() const { return finished_.load(std::memory_order_acquire); }
    /// Blocks until finished() (no timeout: the export always ends, soonest after cancel()).
    void wait() const { finished_.wait(false, std::memory_order_acquire); }
    /// The outcome; only meaningful once finished().
    const Result& result() const { return result_; }
    const Request& request() const { return request_; }

private:
    Request request_;
    fx::CheckedEffect effect_;
    ProgressFn observer_;
    mutable std::mutex mutex_;
    Status status_;  ///< guarded by mutex_
    Result result_;  ///< written by the worker before finished_ is set
    std::atomic<bool> finished_{false};
    std::jthread thread_;  ///< last: starts once everything it uses exists
};

}  // namespace neatfx::exports
