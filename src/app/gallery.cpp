// The editor's gallery actions (app.h): Publish in the background and its answer in the status
// bar, and a gallery effect opened as a seed, each remembered for "Branch of" (gallery_links.h).
#include <chrono>

#include "app/app.h"
#include "io/effect_file.h"

namespace neatfx::app {

void App::publish_failed(const std::string& message) {
    ++last_publish_.count;
    last_publish_.outcome = "failed";
    last_publish_.id.clear();
    last_publish_.url.clear();
    last_publish_.error = message;
    error("Publish: " + message);
}

void App::start_publish(int slot, const PublishRequest& request) {
    if (publish_job_.valid()) return publish_failed("a publish is on its way: wait for its answer");
    if (slot < 0 || slot >= iec::kCandidates) return publish_failed("select a candidate to publish");
    const std::string server = server_address(request.server);
    if (server.empty()) return publish_failed("type the gallery server's address (neatfx serve prints it)");
    if (request.token.empty()) return publish_failed("type your publishing token (neatfx serve --add-user NAME prints one)");
    prefs_.gallery_server = server;
    prefs_.gallery_token = request.token;
    const evo::EffectAsset& c = session_.candidate(slot);
    std::string file;
    try {
        file = io::effect_to_text(c);
    } catch (const io::EffectFileError& e) {
        return publish_failed(e.what());
    }
    std::vector<std::string> parents;
    if (!request.parent.empty()) parents.push_back(request.parent);
    publish_server_ = server;
    publish_lineage_ = c.lineage.id;
    publish_started_frame_ = frame_;
    publish_job_ = std::async(std::launch::async, server::publish, server, request.token, request.title, parents, std::move(file));
    info("Publishing candidate " + std::to_string(slot + 1) + " to " + server + "...");
}

void App::poll_publish() {
    if (!publish_job_.valid() || publish_job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    const server::PublishAnswer a = publish_job_.get();
    last_publish_.frames_during = frame_ - publish_started_frame_;
    if (!a.ok()) {
        return publish_failed((a.status != 0 ? "HTTP " + std::to_string(a.status) + ": " : std::string()) + a.error);
    }
    ++last_publish_.count;
    last_publish_.outcome = "published";
    last_publish_.id = a.id;
    last_publish_.url = a.url;
    last_publish_.error.clear();
    const std::string noted = publish_lineage_.empty() ? "" : session_.note_gallery_id(publish_lineage_, a.id);
    report(noted.empty() ? noted : "Published, but not remembered as a gallery effect: " + noted,
           "Published: " + publish_server_ + a.url);
}

void App::open_gallery_seed(const evo::EffectAsset& effect, const std::string& gallery_id, const std::string& title) {
    std::string result = session_.load_effect_as_seed(effect, title);
    // The seed's lineage id as the session holds it (it gives one to a file without).
    if (result.empty()) result = session_.note_gallery_id(session_.candidate(0).lineage.id, gallery_id);
    report(result, "Opened \"" + title + "\" from the gallery as the seed of a new generation");
    if (mode_ == Mode::Zoom) zoom_slot_ = 0;
}

}  // namespace neatfx::app
