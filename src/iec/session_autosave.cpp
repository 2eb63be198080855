// Opening and autosaving the editor's session (iec/session_autosave.h).
#include "iec/session_autosave.h"

#include <system_error>
#include <utility>

namespace neatfx::iec {

std::filesystem::path keep_bad(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path kept = path;
    kept += ".bad";
    for (int k = 1; std::filesystem::exists(kept, ec) && k < 1000; ++k) {
        kept = path;
        kept += ".bad" + std::to_string(k);
    }
    if (std::filesystem::exists(kept, ec)) return {};
    std::filesystem::rename(path, kept, ec);
    return ec ? std::filesystem::path() : kept;
}

SessionAutosave::SessionAutosave(std::filesystem::path path, Clock clock)
    : path_(std::move(path)), clock_(std::move(clock)) {}

SessionAutosave::Opened SessionAutosave::open(const std::function<Session()>& fresh) {
    std::error_code ec;
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
    if (std::filesystem::exists(path_, ec)) {
        try {
            return {load_session(path_), "Reopened " + path_.string(), false};
        } catch (const std::exception& e) {
            // Never overwrite what the designer had: keep the bad file beside it.
            const std::filesystem::path kept = keep_bad(path_);
            Opened out{fresh(), "", true};
            if (kept.empty()) {  // it stays where it is, and the new session goes beside it
                path_ += ".new";
                out.message = std::string(e.what()) + " (it could not be moved aside; started a new session in " +
                              path_.filename().string() + ")";
            } else {
                out.message = std::string(e.what()) + " (kept as " + kept.filename().string() + "; started a new session)";
            }
            save_fresh(out);
            return out;
        }
    }
    Opened out{fresh(), "", false};
    save_fresh(out);
    return out;
}

void SessionAutosave::save_fresh(Opened& out) {
    try {
        save_session(path_, out.session, cache_);
        out.session.mark_saved();
    } catch (const std::exception& e) {
        out.error = true;
        out.message += (out.message.empty() ? "" : "; ") + std::string(e.what());
    }
}

std::string SessionAutosave::tick(Session& session, bool at_exit) {
    const double now = clock_();
    std::string failure;
    if (std::string e = writer_.take_error(); !e.empty()) {
        last_failure_ = now;
        retry_ = true;  // what failed was marked saved when it was queued
        failure = "autosave failed: " + e;
    }
    if (!session.dirty() && !retry_) return failure;
    if (!at_exit && now - last_failure_ < kRetrySeconds) return failure;  // a failing disk: every two seconds
    std::string text = cache_.text(session);
    if (std::string e = session_size_error(path_, text.size()); !e.empty()) {
        last_failure_ = now;
        retry_ = true;
        return "autosave failed: " + e;
    }
    writer_.save(path_, std::move(text));
    session.mark_saved();
    retry_ = false;
    return failure;
}

std::string SessionAutosave::finish() {
    writer_.flush();
    return writer_.take_error();
}

}  // namespace neatfx::iec
