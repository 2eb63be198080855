// The editor's autosave writer: session text written atomically on a worker thread, so the UI
// never waits for the disk; the newest request wins and the destructor finishes what is queued
// (docs/architecture.md, "Autosave").
#pragma once

#include <condition_variable>
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace neatfx::iec {

class AutosaveWriter {
public:
    AutosaveWriter();
    ~AutosaveWriter();  ///< writes what is queued, then stops the worker
    AutosaveWriter(const AutosaveWriter&) = delete;
    AutosaveWriter& operator=(const AutosaveWriter&) = delete;

    /// Queues `text` for `path` and returns at once; replaces a queued, not yet started write.
    /// (Check the size first: session_size_error, iec/session_file.h.)
    void save(std::filesystem::path path, std::string text);
    /// Blocks until nothing is queued or being written.
    void flush();
    /// The error of the last finished write ("" when it succeeded), once: a later call gives ""
    /// until another write fails.
    std::string take_error();
    /// Writes finished so far (tests).
    size_t writes() const;

private:
    struct Job {
        std::filesystem::path path;
        std::string text;
    };
    void run();

    mutable std::mutex mutex_;
    std::condition_variable wake_;  ///< a job was queued, or stop
    std::condition_variable idle_;  ///< a job finished
    std::optional<Job> queued_;
    bool busy_ = false;
    bool stop_ = false;
    std::string error_;
    size_t writes_ = 0;
    std::thread worker_;  ///< last: starts after the state above exists
};

}  // namespace neatfx::iec
