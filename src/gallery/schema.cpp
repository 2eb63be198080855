// The migrations, per dialect, and the placeholder numbering for PostgreSQL (schema.h).
#include "gallery/schema.h"

#include <stdexcept>

namespace neatfx::gallery {

std::vector<std::string> migration(Dialect dialect, int version) {
    const bool pg = dialect == Dialect::Postgres;
    const std::string serial = pg ? "BIGSERIAL PRIMARY KEY" : "INTEGER PRIMARY KEY AUTOINCREMENT";
    const std::string bytes = pg ? "BYTEA" : "BLOB";
    const std::string integer = pg ? "BIGINT" : "INTEGER";
    if (version == 1) {
        return {
            "CREATE TABLE users (id " + serial + ", name TEXT NOT NULL UNIQUE)",
            // hash: SHA-256 of the token; lookup: its first 8 bytes, the indexed part.
            "CREATE TABLE tokens (hash " + bytes + " NOT NULL PRIMARY KEY, lookup " + bytes +
                " NOT NULL, user_id " + integer + " NOT NULL REFERENCES users (id))",
            "CREATE INDEX tokens_lookup ON tokens (lookup)",
            // seq: publish order; file: the bytes as published.
            "CREATE TABLE effects (seq " + serial + ", id TEXT NOT NULL UNIQUE, title TEXT NOT NULL, author_id " +
                integer + " NOT NULL REFERENCES users (id), effect_class TEXT NOT NULL, created " + integer +
                " NOT NULL, file " + bytes + " NOT NULL, rating_sum " + integer + " NOT NULL DEFAULT 0, rating_count " +
                integer + " NOT NULL DEFAULT 0)",
            "CREATE TABLE parents (child_id TEXT NOT NULL REFERENCES effects (id), position " + integer +
                " NOT NULL, parent_id TEXT NOT NULL REFERENCES effects (id), PRIMARY KEY (child_id, position))",
            "CREATE INDEX parents_parent ON parents (parent_id)",
            "CREATE TABLE ratings (effect_id TEXT NOT NULL REFERENCES effects (id), user_id " + integer +
                " NOT NULL REFERENCES users (id), stars " + integer +
                " NOT NULL CHECK (stars BETWEEN 1 AND 5), PRIMARY KEY (effect_id, user_id))",
        };
    }
    throw std::out_of_range("no schema migration " + std::to_string(version));
}

std::string numbered_placeholders(const std::string& sql) {
    std::string out;
    int n = 0;
    for (const char c : sql) {
        if (c == '?') {
            out += '$' + std::to_string(++n);
        } else {
            out += c;
        }
    }
    return out;
}

}  // namespace neatfx::gallery
