// The PostgreSQL store (libpqxx): for a studio or a community, one database many servers can
// share. Statements are prepared once per pooled connection; every call is one transaction.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace neatfx::gallery {

class Repository;

/// Connects to `uri` (libpq's postgresql:// form), migrating the database to kSchemaVersion
/// (under an advisory lock, so servers starting together migrate once). Throws StoreError
/// (Storage) naming what failed; the password in the URI is never repeated.
std::unique_ptr<Repository> open_postgres(const std::string& uri, std::optional<uint64_t> id_seed);

}  // namespace neatfx::gallery
