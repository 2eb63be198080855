// The preview cache and its render workers (previews.h).
#include "server/previews.h"

#include <fstream>
#include <sstream>

#include "export/export.h"
#include "gallery/repository.h"
#include "io/effect_file.h"

namespace neatfx::server {

namespace {

std::optional<std::string> read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

Previews::Previews(std::filesystem::path dir, PreviewOptions options) : dir_(std::move(dir)), options_(options) {
    std::filesystem::create_directories(dir_);
    for (int i = 0; i < std::max(1, options_.workers); ++i) {
        workers_.emplace_back([this](std::stop_token stop) { work(stop); });
    }
}

Previews::~Previews() {
    for (auto& w : workers_) w.request_stop();
    wake_.notify_all();
    workers_.clear();  // joins
}

std::filesystem::path Previews::path_for(const std::string& id) const {
    if (!gallery::valid_gallery_id(id)) throw std::invalid_argument("preview of a malformed id");
    return dir_ / (id + ".gif");
}

Preview Previews::get(const std::string& id, const std::string& file) {
    const auto path = path_for(id);
    if (auto cached = read_file(path)) return {Preview::Status::Ok, std::move(*cached), true, ""};
    std::shared_future<Preview> pending;
    {
        std::lock_guard lock(mutex_);
        if (auto it = in_flight_.find(id); it != in_flight_.end()) {
            pending = it->second;
        } else {
            if (in_flight_.size() >= options_.max_waiting) {
                return {Preview::Status::Busy, "", false, "too many previews are being rendered; try again soon"};
            }
            Job job{id, file, {}};
            pending = job.done.get_future().share();
            in_flight_.emplace(id, pending);
            queue_.push_back(std::move(job));
        }
    }
    wake_.notify_one();
    return pending.get();
}

void Previews::work(std::stop_token stop) {
    for (;;) {
        Job job;
        {
            std::unique_lock lock(mutex_);
            if (!wake_.wait(lock, stop, [this] { return !queue_.empty(); })) break;
            job = std::move(queue_.front());
            queue_.pop_front();
        }
        Preview result = render(job.id, job.file);
        {
            std::lock_guard lock(mutex_);
            in_flight_.erase(job.id);
        }
        job.done.set_value(std::move(result));
    }
    // Stopping: whoever still waits gets an answer.
    std::lock_guard lock(mutex_);
    for (Job& job : queue_) job.done.set_value({Preview::Status::Busy, "", false, "the server is stopping"});
    queue_.clear();
}

Preview Previews::render(const std::string& id, const std::string& file) const {
    Preview out;
    try {
        const evo::EffectAsset asset = io::effect_from_text(file);
        exports::Request request;
        request.kind = exports::Kind::Gif;
        request.output = path_for(id);
        request.frame.width = request.frame.height = options_.size;
        request.frames = options_.frames;
        request.flipbook.fps = options_.fps;
        request.flipbook.warmup = options_.warmup;
        request.effect_name = id;
        const exports::Result result = exports::run_export(request, asset.effect);
        if (!result.ok()) {
            out.error = "preview of " + id + ": " + result.error;
            return out;
        }
    } catch (const std::exception& e) {
        out.error = "preview of " + id + ": " + e.what();
        return out;
    }
    if (auto gif = read_file(path_for(id))) {
        out.status = Preview::Status::Ok;
        out.gif = std::move(*gif);
    } else {
        out.error = "preview of " + id + ": the rendered file cannot be read back";
    }
    return out;
}

}  // namespace neatfx::server
