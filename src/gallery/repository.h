// The gallery store's one interface: published effects (their exact bytes and their records),
// users and their publishing tokens, ratings. Two implementations (SQLite, PostgreSQL) sit behind
// it and pass the same tests; open_repository picks one from a "sqlite:PATH" or "postgresql://"
// address. Every implementation is safe to call from many threads at once.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gallery/record.h"

namespace neatfx::gallery {

/// True if `id` is a gallery id: exactly 16 lower-case hex digits.
bool valid_gallery_id(std::string_view id);

/// "" if `title` can be published (1..kMaxTitleBytes bytes of well-formed UTF-8, no control
/// characters; anything else, markup included, is kept as it is), else what is wrong.
std::string title_problem(std::string_view title);

/// What went wrong in a store call, so the server can answer with the right status.
enum class ErrorKind {
    BadInput,  ///< the request is malformed (a bad id, title, name, stars value): 400
    NotFound,  ///< a well-formed id that names no effect (a parent, a rated effect): 404
    Storage,   ///< the database failed (cannot open, disk full, lost connection): 500
};

struct StoreError : std::runtime_error {
    StoreError(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind(kind) {}
    ErrorKind kind;
};

inline constexpr size_t kMaxUserNameBytes = 64;   ///< bytes of a user name
inline constexpr size_t kMaxListLimit = 100;      ///< rows one list call returns at most
inline constexpr int64_t kMaxListOffset = 1000000;  ///< the deepest page a list call reaches
inline constexpr size_t kMaxLineage = 256;        ///< ancestors a lineage call returns at most
inline constexpr int kMaxLineageDepth = 256;      ///< generations a lineage walk goes back at most

/// One effect to store. `file` is kept byte for byte; the caller has validated it (upload.h).
struct Publication {
    std::string file;                  ///< the .neatfx file's bytes
    std::string title;                 ///< valid UTF-8, 1..kMaxTitleBytes bytes
    std::string author;                ///< a user's name (user_for_token's answer)
    std::string effect_class;          ///< fx::class_name of the file's class
    std::vector<std::string> parents;  ///< gallery ids, each must exist; at most evo::kMaxParents
    int64_t created = 0;               ///< seconds since 1970-01-01 UTC
};

enum class Sort {
    New,  ///< newest first (publish order)
    Top,  ///< highest mean rating first, then more ratings, then newest; unrated last
};

struct ListQuery {
    Sort sort = Sort::New;
    size_t limit = 20;   ///< 1..kMaxListLimit
    int64_t offset = 0;  ///< 0..kMaxListOffset
};

/// The store. The public calls check their arguments (ids: valid_gallery_id; names, stars,
/// limits) before any query, then call the implementation's do_* functions, which may assume
/// them valid. Malformed ids read as unknown ones (nullopt), as the server answers both 404.
class Repository {
public:
    virtual ~Repository() = default;

    /// Makes the user NAME if new and gives it a fresh token (existing tokens stay valid). Only
    /// the token's SHA-256 is stored: the token returned here is the one copy. Throws StoreError
    /// (BadInput: a name that is empty, longer than kMaxUserNameBytes, or not printable ASCII).
    std::string add_user(const std::string& name);
    /// The name of the user the token belongs to, or nullopt (hashes compared in constant time).
    std::optional<std::string> user_for_token(std::string_view token);

    /// Stores the effect in one transaction (all of it or nothing) and returns its record with
    /// a fresh id. Throws StoreError: NotFound for a parent that is not stored, BadInput for a
    /// malformed parent id, a repeated parent, too many parents or a bad title, Storage when
    /// the database fails.
    EffectRecord publish(const Publication& publication);

    /// The file exactly as published, or nullopt for an unknown (or malformed) id.
    std::optional<std::string> file(const std::string& id);
    /// The record, or nullopt for an unknown (or malformed) id.
    std::optional<EffectRecord> record(const std::string& id);
    /// A page of the gallery. Throws StoreError (BadInput) for a limit or offset out of range.
    std::vector<EffectRecord> list(const ListQuery& query);
    /// The ancestors of `id`, oldest first: every effect reachable through the parents (each
    /// once, however many paths lead to it), in publish order, which puts every parent before
    /// its children (a crossover's parents in the order they were published, not the order it
    /// names them). The walk goes back at most kMaxLineageDepth generations and keeps the
    /// newest kMaxLineage ancestors. nullopt for an unknown id.
    std::optional<std::vector<EffectRecord>> lineage(const std::string& id);
    /// The effects that name `id` as a parent, in publish order (at most kMaxListLimit, the
    /// first published); nullopt for an unknown id.
    std::optional<std::vector<EffectRecord>> children(const std::string& id);
    /// The user's rating of the effect, 1..5 stars; rating again replaces the user's earlier
    /// one. Returns the effect's record with its new mean. Throws StoreError (NotFound: no such
    /// effect or user; BadInput: stars out of range).
    EffectRecord rate(const std::string& id, const std::string& user, int stars);

    /// Effects stored (tests and the load benchmark count with it).
    virtual int64_t effect_count() = 0;
    /// The schema version the database is at (kSchemaVersion once opened).
    virtual int schema_version() = 0;

protected:
    /// `seed`: the seed of the id generator (nullopt: from the OS).
    explicit Repository(std::optional<uint64_t> seed);
    /// A fresh effect id (16 lower-case hex digits) from the store's generator; thread-safe.
    std::string new_id();

private:
    virtual void do_add_token(const std::string& name, const std::string& token_hash) = 0;
    /// The users whose stored token hash begins with `hash`'s first kTokenLookupBytes; the
    /// caller compares the whole hash (token.h). Each entry: (name, stored hash).
    virtual std::vector<std::pair<std::string, std::string>> do_token_candidates(const std::string& hash) = 0;
    virtual void do_publish(const EffectRecord& record, const std::string& file) = 0;
    virtual std::optional<std::string> do_file(const std::string& id) = 0;
    virtual std::optional<EffectRecord> do_record(const std::string& id) = 0;
    virtual std::vector<EffectRecord> do_list(const ListQuery& query) = 0;
    virtual std::vector<EffectRecord> do_lineage(const std::string& id) = 0;
    virtual std::vector<EffectRecord> do_children(const std::string& id) = 0;
    virtual void do_rate(const std::string& id, const std::string& user, int stars) = 0;

    struct IdSource;
    std::shared_ptr<IdSource> ids_;
};

inline constexpr int kSchemaVersion = 1;  ///< the migrations in sqlite_store.cpp and postgres_store.cpp

/// Opens (creating if needed, and migrating to the current schema) the store at `address`:
/// "sqlite:PATH" (a file; "sqlite::memory:" a private in-memory store) or "postgresql://..."
/// (a libpq connection URI). `id_seed`: the seed of the generator that makes effect ids;
/// nullopt = from the OS. Throws StoreError (BadInput for any other address, Storage when the
/// database cannot be opened or migrated).
std::unique_ptr<Repository> open_repository(const std::string& address,
                                            std::optional<uint64_t> id_seed = std::nullopt);

}  // namespace neatfx::gallery
