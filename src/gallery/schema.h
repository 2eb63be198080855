// The gallery's schema and queries, written once for both databases: the versioned migrations
// (schema_version holds the version reached; migration K brings a database from K-1 to K) and
// the statements the stores run, with `?` placeholders (the PostgreSQL store numbers them).
#pragma once

#include <string>
#include <vector>

namespace neatfx::gallery {

enum class Dialect { Sqlite, Postgres };

/// The statements of migration `version` (1..kSchemaVersion) in `dialect`.
std::vector<std::string> migration(Dialect dialect, int version);

/// `sql` with its `?` placeholders written $1, $2, ... (PostgreSQL's); the queries below hold no
/// `?` inside a literal.
std::string numbered_placeholders(const std::string& sql);

namespace sql {

inline constexpr const char* kCreateVersionTable = "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)";
inline constexpr const char* kVersion = "SELECT COALESCE(MAX(version), 0) FROM schema_version";
inline constexpr const char* kSetVersion = "INSERT INTO schema_version (version) VALUES (?)";

inline constexpr const char* kAddUser = "INSERT INTO users (name) VALUES (?) ON CONFLICT (name) DO NOTHING";
inline constexpr const char* kAddToken =
    "INSERT INTO tokens (hash, lookup, user_id) VALUES (?, ?, (SELECT id FROM users WHERE name = ?))";
inline constexpr const char* kTokenCandidates =
    "SELECT u.name, t.hash FROM tokens t JOIN users u ON u.id = t.user_id WHERE t.lookup = ?";
inline constexpr const char* kUserId = "SELECT id FROM users WHERE name = ?";

inline constexpr const char* kEffectExists = "SELECT 1 FROM effects WHERE id = ?";
inline constexpr const char* kInsertEffect =
    "INSERT INTO effects (id, title, author_id, effect_class, created, file) VALUES (?, ?, ?, ?, ?, ?)";
inline constexpr const char* kInsertParent = "INSERT INTO parents (child_id, position, parent_id) VALUES (?, ?, ?)";

inline constexpr const char* kFile = "SELECT file FROM effects WHERE id = ?";
/// The columns of a record, in this order: id, title, author, class, created, rating sum, count.
#define NEATFX_GALLERY_RECORD                                                                       \
    "SELECT e.id, e.title, u.name, e.effect_class, e.created, e.rating_sum, e.rating_count "       \
    "FROM effects e JOIN users u ON u.id = e.author_id "
inline constexpr const char* kRecord = NEATFX_GALLERY_RECORD "WHERE e.id = ?";
inline constexpr const char* kParents = "SELECT parent_id FROM parents WHERE child_id = ? ORDER BY position";
inline constexpr const char* kListNew = NEATFX_GALLERY_RECORD "ORDER BY e.seq DESC LIMIT ? OFFSET ?";
inline constexpr const char* kListTop =
    NEATFX_GALLERY_RECORD
    "ORDER BY CASE WHEN e.rating_count = 0 THEN 0 ELSE e.rating_sum * 1.0 / e.rating_count END DESC, "
    "e.rating_count DESC, e.seq DESC LIMIT ? OFFSET ?";
/// Newest first (the caller reverses); parameters: the id, the depth bound, the row bound.
inline constexpr const char* kLineage =
    "WITH RECURSIVE walk (id, depth) AS ("
    " SELECT parent_id, 1 FROM parents WHERE child_id = ?"
    " UNION"
    " SELECT p.parent_id, w.depth + 1 FROM parents p JOIN walk w ON p.child_id = w.id WHERE w.depth < ?) " NEATFX_GALLERY_RECORD
    "WHERE e.id IN (SELECT id FROM walk) ORDER BY e.seq DESC LIMIT ?";
inline constexpr const char* kChildren =
    NEATFX_GALLERY_RECORD "WHERE e.id IN (SELECT child_id FROM parents WHERE parent_id = ?) ORDER BY e.seq LIMIT ?";
#undef NEATFX_GALLERY_RECORD

inline constexpr const char* kRate =
    "INSERT INTO ratings (effect_id, user_id, stars) VALUES (?, ?, ?) "
    "ON CONFLICT (effect_id, user_id) DO UPDATE SET stars = excluded.stars";
inline constexpr const char* kUpdateMean =
    "UPDATE effects SET rating_sum = (SELECT COALESCE(SUM(stars), 0) FROM ratings WHERE effect_id = ?), "
    "rating_count = (SELECT COUNT(*) FROM ratings WHERE effect_id = ?) WHERE id = ?";
inline constexpr const char* kCount = "SELECT COUNT(*) FROM effects";

}  // namespace sql

}  // namespace neatfx::gallery
