// The autosave writer's worker (iec/autosave.h).
#include "iec/autosave.h"

#include <utility>

#include "io/atomic_write.h"

namespace neatfx::iec {

AutosaveWriter::AutosaveWriter() : worker_([this] { run(); }) {}

AutosaveWriter::~AutosaveWriter() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
}

void AutosaveWriter::save(std::filesystem::path path, std::string text) {
    {
        std::lock_guard lock(mutex_);
        queued_ = Job{std::move(path), std::move(text)};
    }
    wake_.notify_one();
}

void AutosaveWriter::flush() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return !queued_ && !busy_; });
}

std::string AutosaveWriter::take_error() {
    std::lock_guard lock(mutex_);
    return std::exchange(error_, std::string());
}

size_t AutosaveWriter::writes() const {
    std::lock_guard lock(mutex_);
    return writes_;
}

void AutosaveWriter::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || queued_.has_value(); });
        if (!queued_) return;  // stopping, and everything queued is written
        Job job = std::move(*queued_);
        queued_.reset();
        busy_ = true;
        lock.unlock();
        std::string err = io::write_file_atomic(job.path, job.text);
        lock.lock();
        busy_ = false;
        error_ = std::move(err);
        ++writes_;
        idle_.notify_all();
    }
}

}  // namespace neatfx::iec
