// The background export (export/background.h): a std::jthread whose stop token is the
// export's cancellation, its progress behind a mutex.
#include "export/background.h"

#include <utility>

namespace neatfx::exports {

BackgroundExport::BackgroundExport(Request request, const fx::CheckedEffect& effect, ProgressFn observer)
    : request_(std::move(request)), effect_(effect), observer_(std::move(observer)) {
    thread_ = std::jthread([this](std::stop_token stop) {
        Result r = run_export(
            request_, effect_,
            [this](Phase phase, int done, int total) {
                {
                    const std::lock_guard lock(mutex_);
                    status_ = {phase, done, total};
                }
                if (observer_) observer_(phase, done, total);
            },
            stop);
        result_ = std::move(r);
        finished_.store(true, std::memory_order_release);
        finished_.notify_all();
    });
}

BackgroundExport::~BackgroundExport() {
    thread_.request_stop();
    if (thread_.joinable()) thread_.join();
}

void BackgroundExport::cancel() { thread_.request_stop(); }

bool BackgroundExport::cancelling() const { return thread_.get_stop_token().stop_requested(); }

Status BackgroundExport::status() const {
    const std::lock_guard lock(mutex_);
    return status_;
}

}  // namespace neatfx::exports
