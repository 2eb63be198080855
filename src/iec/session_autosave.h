// The editor's session on disk: opened (or started anew, a file that does not load kept beside it
// as .bad), then written by an AutosaveWriter whenever it changed; a failed write (the disk, or a
// session over kMaxSessionFileBytes) is retried every kRetrySeconds of an injected clock, and at
// exit at once (docs/architecture.md, "Autosave").
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "iec/autosave.h"
#include "iec/session.h"
#include "iec/session_file.h"

namespace neatfx::iec {

/// Moves `path` aside to PATH.bad (or .bad1, .bad2, ... when taken: nothing is overwritten);
/// the name it now has, or "" when it could not be moved.
std::filesystem::path keep_bad(const std::filesystem::path& path);

class SessionAutosave {
public:
    using Clock = std::function<double()>;  ///< seconds, never going back
    static constexpr double kRetrySeconds = 2.0;

    SessionAutosave(std::filesystem::path path, Clock clock);

    struct Opened {
        Session session;
        std::string message;  ///< "Reopened PATH", or what went wrong (error set)
        bool error = false;
    };
    /// The session in path(): loaded, or fresh() when there is none or it does not load (then
    /// kept as .bad, and the message says so; if it cannot be moved, path() becomes PATH.new);
    /// a fresh session is written at once.
    Opened open(const std::function<Session()>& fresh);
    /// At the end of a frame: queues `session` when it changed since the last write, or when the
    /// last write failed and kRetrySeconds have passed (at once when `at_exit`). "" or the failure
    /// to show the designer.
    std::string tick(Session& session, bool at_exit = false);
    /// Waits for the queued write (its error stays for the next tick).
    void flush() { writer_.flush(); }
    /// Waits for the queued write; its error, or "".
    std::string finish();
    const std::filesystem::path& path() const { return path_; }

private:
    void save_fresh(Opened& out);  ///< writes out.session at once; a failure goes into out's message

    std::filesystem::path path_;
    Clock clock_;
    SessionTextCache cache_;  ///< re-serializes only what changed
    AutosaveWriter writer_;   ///< writes on its own thread
    bool retry_ = false;      ///< the last write failed: write again even if unchanged
    double last_failure_ = -1e300;
};

}  // namespace neatfx::iec
