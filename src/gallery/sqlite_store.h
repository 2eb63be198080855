// The SQLite store (libsqlite3): the embedded default. One file in WAL mode with synchronous =
// FULL, so a committed publish survives a crash or a kill -9; a pool of connections (busy
// timeout for writers waiting on each other) serves many threads.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace neatfx::gallery {

class Repository;

/// Opens or creates the store in the file at `path` (":memory:": a private in-memory store on
/// one connection), migrated to kSchemaVersion. Throws StoreError (Storage).
std::unique_ptr<Repository> open_sqlite(const std::string& path, std::optional<uint64_t> id_seed);

}  // namespace neatfx::gallery
