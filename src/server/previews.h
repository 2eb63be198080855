// The preview GIFs of GET /api/effects/ID/preview.gif: rendered by the export module
// (exports::run_export, headless EGL) on a few worker threads of their own, so a slow render
// never holds up the other requests, and cached on disk as DIR/ID.gif (written atomically; the
// name is the validated id alone). Concurrent requests for one id share one render; when too
// many renders wait, a request is refused (503) instead of queued.
#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace neatfx::server {

struct PreviewOptions {
    int size = 128;          ///< pixels, square
    int frames = 40;         ///< at fps: 2 s
    double fps = 20.0;
    double warmup = 2.0;     ///< seconds simulated before the first frame
    int workers = 1;         ///< renders at once
    size_t max_waiting = 8;  ///< renders queued or running; more are refused
};

struct Preview {
    enum class Status { Ok, Busy, Failed } status = Status::Failed;
    std::string gif;        ///< the file's bytes (Ok)
    bool cached = false;    ///< read from the cache rather than rendered for this request
    std::string error;      ///< Busy or Failed: why
};

class Previews {
public:
    /// Creates `dir` if needed. Throws std::filesystem::filesystem_error if it cannot.
    Previews(std::filesystem::path dir, PreviewOptions options);
    ~Previews();
    Previews(const Previews&) = delete;
    Previews& operator=(const Previews&) = delete;

    /// The preview of effect `id` (a valid gallery id) whose file is `file`: from the cache, or
    /// rendered now (this call waits for it).
    Preview get(const std::string& id, const std::string& file);

private:
    struct Job {
        std::string id, file;
        std::promise<Preview> done;
    };
    std::filesystem::path path_for(const std::string& id) const;
    void work(std::stop_token stop);
    Preview render(const std::string& id, const std::string& file) const;

    std::filesystem::path dir_;
    PreviewOptions options_;
    std::mutex mutex_;
    std::condition_variable_any wake_;
    std::deque<Job> queue_;
    std::map<std::string, std::shared_future<Preview>> in_flight_;
    std::vector<std::jthread> workers_;
};

}  // namespace neatfx::server
