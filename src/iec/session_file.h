// The session file: a whole iec::Session as versioned, strictly validated JSON (compact, keys
// sorted), autosaved after every action so the editor reopens where it was, after kill -9 too.
// Candidates are effect-file objects (io/effect_file.h). Version 6 added the gallery links, 5 each
// generation's pins and the evolution's output_activation_prob, 4 each generation's rejections, 3
// the favourites; files of versions 5 to 1 (an innovation history) still load, tests/iec/data
// keeps one of each. Errors name the field ("generations[2].candidates[4].genome...").
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "iec/session.h"

namespace neatfx::iec {

/// Thrown for a bad session file or a failed save; what() = "field.path: reason" (the file
/// functions prefix the path).
struct SessionFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kSessionFormatVersion = 6;
inline constexpr size_t kMaxSessionFileBytes = size_t{256} << 20;  ///< bytes (~40 KB per generation of small genomes)

/// The JSON object for `session` (format above).
nlohmann::json session_to_json(const Session& session);

/// Parses and validates; throws SessionFileError naming the field. The session is clean
/// (dirty() false).
Session session_from_json(const nlohmann::json& j);

/// Compact JSON, sorted keys, trailing newline: the same session gives the same bytes.
std::string session_to_text(const Session& session);

/// Refuses text over kMaxSessionFileBytes or nested too deep before parsing, then parses and
/// validates. Throws SessionFileError.
Session session_from_text(std::string_view text);

/// Autosave's serializer: text(s) is session_to_text(s), byte for byte, but each generation's
/// candidates are turned into JSON once and reused while they compare equal to the copy kept
/// here (the current generation, which settings edits change, is always redone). At 300
/// generations a save costs ~1/200 of session_to_text (bench/bench_session.cpp). Any session may
/// pass through one cache (it compares); the editor keeps one for its autosave.
class SessionTextCache {
public:
    std::string text(const Session& session);
    /// Generations the last text() took from the cache (tests; the rest were serialized).
    size_t reused() const { return reused_; }

private:
    struct Entry {
        std::array<evo::EffectAsset, kCandidates> candidates;  ///< as they were serialized
        std::string text;                                    ///< their JSON array, compact
    };
    std::vector<Entry> entries_;  ///< by generation index
    size_t reused_ = 0;
};

/// "" when session text of `bytes` bytes can be saved to `path`, else the message naming it
/// (over kMaxSessionFileBytes, which load_session could not read back).
std::string session_size_error(const std::filesystem::path& path, size_t bytes);

/// Writes atomically (temporary file, fsync, rename): a crash leaves the old file or the new
/// one. Throws SessionFileError naming the path (also when the text would exceed
/// kMaxSessionFileBytes, which load_session could not read back; the old file stays). The
/// caller marks the session saved.
void save_session(const std::filesystem::path& path, const Session& session);
/// The same through `cache` (the editor's autosave keeps one per session file).
void save_session(const std::filesystem::path& path, const Session& session, SessionTextCache& cache);

/// Reads (size checked first) and validates. Throws SessionFileError beginning with the path.
Session load_session(const std::filesystem::path& path);

}  // namespace neatfx::iec
