// The SQLite store (sqlite_store.h): connections with their cached statements, the
// transactions, and the Repository calls in SQL from schema.h.
#include "gallery/sqlite_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "gallery/pool.h"
#include "gallery/repository.h"
#include "gallery/schema.h"
#include "gallery/token.h"

namespace neatfx::gallery {

namespace {

constexpr int kBusyTimeoutMs = 10000;  ///< how long a writer waits for another's transaction
constexpr size_t kConnections = 16;    ///< the pool's bound (WAL readers run side by side)

[[noreturn]] void fail(sqlite3* db, const std::string& what) {
    throw StoreError(ErrorKind::Storage, "sqlite: " + what + ": " + (db != nullptr ? sqlite3_errmsg(db) : "out of memory"));
}

/// A prepared statement of a connection, reset (and its bindings cleared) when the use ends.
class Query {
public:
    Query(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
    Query(const Query&) = delete;
    ~Query() {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    Query& text(int i, std::string_view v) {
        check(sqlite3_bind_text64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
        return *this;
    }
    Query& blob(int i, std::string_view v) {
        check(sqlite3_bind_blob64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT));
        return *this;
    }
    Query& integer(int i, int64_t v) {
        check(sqlite3_bind_int64(stmt_, i, v));
        return *this;
    }
    /// Steps once: true while there is a row.
    bool step() {
        const int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        fail(db_, sqlite3_sql(stmt_));
    }
    std::string column_bytes(int i) {
        const void* data = sqlite3_column_blob(stmt_, i);
        const int n = sqlite3_column_bytes(stmt_, i);
        return data == nullptr ? std::string() : std::string(static_cast<const char*>(data), static_cast<size_t>(n));
    }
    int64_t column_int(int i) { return sqlite3_column_int64(stmt_, i); }

private:
    void check(int rc) {
        if (rc != SQLITE_OK) fail(db_, "bind");
    }
    sqlite3* db_;
    sqlite3_stmt* stmt_;
};

class Connection {
public:
    explicit Connection(const std::string& path) {
        const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
        if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
            const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
            sqlite3_close(db_);
            throw StoreError(ErrorKind::Storage, "sqlite: cannot open " + path + ": " + message);
        }
        sqlite3_busy_timeout(db_, kBusyTimeoutMs);
        exec("PRAGMA journal_mode = WAL");
        exec("PRAGMA synchronous = FULL");
        exec("PRAGMA foreign_keys = ON");
    }
    Connection(const Connection&) = delete;
    ~Connection() {
        for (auto& [sql, stmt] : cache_) sqlite3_finalize(stmt);
        sqlite3_close(db_);
    }
    /// Runs statements that return nothing the caller needs (pragmas, DDL, BEGIN/COMMIT).
    void exec(const std::string& sql) {
        char* error = nullptr;
        if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
            const std::string message = error != nullptr ? error : "unknown error";
            sqlite3_free(error);
            throw StoreError(ErrorKind::Storage, "sqlite: " + sql + ": " + message);
        }
    }
    /// The statement for `sql` (one of schema.h's constants, prepared once per connection).
    Query query(const char* sql) {
        auto it = cache_.find(sql);
        if (it == cache_.end()) {
            sqlite3_stmt* stmt = nullptr;
            if (sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) != SQLITE_OK) fail(db_, sql);
            it = cache_.emplace(sql, stmt).first;
        }
        return Query(db_, it->second);
    }

private:
    sqlite3* db_ = nullptr;
    std::map<const char*, sqlite3_stmt*> cache_;
};

/// BEGIN IMMEDIATE (a writer takes the lock up front, so two never deadlock upgrading) or a
/// deferred read; rolled back unless committed.
class Transaction {
public:
    Transaction(Connection& c, bool write) : c_(c) { c_.exec(write ? "BEGIN IMMEDIATE" : "BEGIN"); }
    Transaction(const Transaction&) = delete;
    ~Transaction() {
        if (!done_) {
            try {
                c_.exec("ROLLBACK");
            } catch (const StoreError&) {  // the failure that got us here is the one reported
            }
        }
    }
    void commit() {
        c_.exec("COMMIT");
        done_ = true;
    }

private:
    Connection& c_;
    bool done_ = false;
};

class SqliteStore final : public Repository {
public:
    SqliteStore(const std::string& path, std::optional<uint64_t> seed)
        : Repository(seed),
          pool_(path == ":memory:" ? 1 : kConnections, [path] { return std::make_unique<Connection>(path); }) {
        auto c = pool_.take();
        Transaction tx(*c, true);
        c->exec(sql::kCreateVersionTable);
        int version = current_version(*c);
        for (++version; version <= kSchemaVersion; ++version) {
            for (const std::string& statement : migration(Dialect::Sqlite, version)) c->exec(statement);
            c->query(sql::kSetVersion).integer(1, version).step();
        }
        tx.commit();
    }

    int64_t effect_count() override {
        auto c = pool_.take();
        auto q = c->query(sql::kCount);
        q.step();
        return q.column_int(0);
    }
    int schema_version() override {
        auto c = pool_.take();
        return current_version(*c);
    }

private:
    static int current_version(Connection& c) {
        auto q = c.query(sql::kVersion);
        q.step();
        return static_cast<int>(q.column_int(0));
    }

    void do_add_token(const std::string& name, const std::string& hash) override {
        std::lock_guard writing(write_mutex_);  // first: a writer waiting its turn holds no connection
        auto c = pool_.take();
        Transaction tx(*c, true);
        c->query(sql::kAddUser).text(1, name).step();
        c->query(sql::kAddToken).blob(1, hash).blob(2, hash.substr(0, kTokenLookupBytes)).text(3, name).step();
        tx.commit();
    }

    std::vector<std::pair<std::string, std::string>> do_token_candidates(const std::string& hash) override {
        auto c = pool_.take();
        auto q = c->query(sql::kTokenCandidates);
        q.blob(1, hash.substr(0, kTokenLookupBytes));
        std::vector<std::pair<std::string, std::string>> out;
        while (q.step()) out.emplace_back(q.column_bytes(0), q.column_bytes(1));
        return out;
    }

    void do_publish(const EffectRecord& r, const std::string& file) override {
        std::lock_guard writing(write_mutex_);  // first: a writer waiting its turn holds no connection
        auto c = pool_.take();
        Transaction tx(*c, true);
        int64_t author = 0;
        {
            auto q = c->query(sql::kUserId);
            if (!q.text(1, r.author).step()) throw StoreError(ErrorKind::NotFound, "no such user: " + r.author);
            author = q.column_int(0);
        }
        for (const std::string& parent : r.parents) {
            auto q = c->query(sql::kEffectExists);
            if (!q.text(1, parent).step()) throw StoreError(ErrorKind::NotFound, "parent " + parent + ": no such effect");
        }
        c->query(sql::kInsertEffect)
            .text(1, r.id)
            .text(2, r.title)
            .integer(3, author)
            .text(4, r.effect_class)
            .integer(5, r.created)
            .blob(6, file)
            .step();
        for (size_t i = 0; i < r.parents.size(); ++i) {
            c->query(sql::kInsertParent).text(1, r.id).integer(2, static_cast<int64_t>(i)).text(3, r.parents[i]).step();
        }
        tx.commit();
    }

    std::optional<std::string> do_file(const std::string& id) override {
        auto c = pool_.take();
        auto q = c->query(sql::kFile);
        if (!q.text(1, id).step()) return std::nullopt;
        return q.column_bytes(0);
    }

    std::optional<EffectRecord> do_record(const std::string& id) override {
        auto c = pool_.take();
        Transaction tx(*c, false);
        auto q = c->query(sql::kRecord);
        q.text(1, id);
        auto rows = read_records(*c, q);
        if (rows.empty()) return std::nullopt;
        return rows.front();
    }

    std::vector<EffectRecord> do_list(const ListQuery& query) override {
        auto c = pool_.take();
        Transaction tx(*c, false);
        auto q = c->query(query.sort == Sort::Top ? sql::kListTop : sql::kListNew);
        q.integer(1, static_cast<int64_t>(query.limit)).integer(2, query.offset);
        return read_records(*c, q);
    }

    std::vector<EffectRecord> do_lineage(const std::string& id) override {
        auto c = pool_.take();
        Transaction tx(*c, false);
        auto q = c->query(sql::kLineage);
        q.text(1, id).integer(2, kMaxLineageDepth).integer(3, static_cast<int64_t>(kMaxLineage));
        auto rows = read_records(*c, q);
        std::reverse(rows.begin(), rows.end());
        return rows;
    }

    std::vector<EffectRecord> do_children(const std::string& id) override {
        auto c = pool_.take();
        Transaction tx(*c, false);
        auto q = c->query(sql::kChildren);
        q.text(1, id).integer(2, static_cast<int64_t>(kMaxListLimit));
        return read_records(*c, q);
    }

    void do_rate(const std::string& id, const std::string& user, int stars) override {
        std::lock_guard writing(write_mutex_);  // first: a writer waiting its turn holds no connection
        auto c = pool_.take();
        Transaction tx(*c, true);
        if (!c->query(sql::kEffectExists).text(1, id).step()) throw StoreError(ErrorKind::NotFound, "no such effect: " + id);
        int64_t user_id = 0;
        {
            auto q = c->query(sql::kUserId);
            if (!q.text(1, user).step()) throw StoreError(ErrorKind::NotFound, "no such user: " + user);
            user_id = q.column_int(0);
        }
        c->query(sql::kRate).text(1, id).integer(2, user_id).integer(3, stars).step();
        c->query(sql::kUpdateMean).text(1, id).text(2, id).text(3, id).step();
        tx.commit();
    }

    /// The rows of a record query (schema.h's column order), each with its parents.
    static std::vector<EffectRecord> read_records(Connection& c, Query& q) {
        std::vector<EffectRecord> out;
        while (q.step()) {
            EffectRecord r;
            r.id = q.column_bytes(0);
            r.title = q.column_bytes(1);
            r.author = q.column_bytes(2);
            r.effect_class = q.column_bytes(3);
            r.created = q.column_int(4);
            r.ratings = q.column_int(6);
            r.rating = r.ratings > 0 ? static_cast<double>(q.column_int(5)) / static_cast<double>(r.ratings) : 0.0;
            out.push_back(std::move(r));
        }
        for (EffectRecord& r : out) {
            auto p = c.query(sql::kParents);
            p.text(1, r.id);
            while (p.step()) r.parents.push_back(p.column_bytes(0));
        }
        return out;
    }

    Pool<Connection> pool_;
    /// This process's writers take turns here rather than in SQLite's busy handler, which
    /// sleeps in steps of up to 100 ms (the busy timeout still covers other processes).
    std::mutex write_mutex_;
};

}  // namespace

std::unique_ptr<Repository> open_sqlite(const std::string& path, std::optional<uint64_t> id_seed) {
    return std::make_unique<SqliteStore>(path, id_seed);
}

}  // namespace neatfx::gallery
