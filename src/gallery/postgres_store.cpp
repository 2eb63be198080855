// The PostgreSQL store (postgres_store.h): pooled libpqxx connections, statements from schema.h
// prepared on first use, bytea for the files and token hashes, errors turned into StoreError.
#include "gallery/postgres_store.h"

#include <pqxx/pqxx>

#include <algorithm>
#include <map>
#include <type_traits>

#include "gallery/pool.h"
#include "gallery/repository.h"
#include "gallery/schema.h"
#include "gallery/token.h"

namespace neatfx::gallery {

namespace {

constexpr size_t kConnections = 16;       ///< the pool's bound
constexpr int64_t kMigrationLock = 0x6e66782d67616cLL;  ///< pg_advisory_xact_lock key ("nfx-gal")

/// The parents of many effects at once, in order (PostgreSQL's arrays; SQLite reads them per row,
/// in process, which costs nothing).
constexpr const char* kParentsOfRows =
    "SELECT child_id, parent_id FROM parents WHERE child_id = ANY (?::text[]) ORDER BY child_id, position";

struct Connection {
    explicit Connection(const std::string& uri) : c(uri) {}
    /// The name `sql` is prepared under on this connection (prepared on first use).
    std::string statement(const char* sql) {
        auto it = names.find(sql);
        if (it == names.end()) {
            std::string name = "q";
            name += std::to_string(names.size());
            c.prepare(name, numbered_placeholders(sql));
            it = names.emplace(sql, name).first;
        }
        return it->second;
    }
    pqxx::connection c;
    std::map<const char*, std::string> names;
};

class PostgresStore final : public Repository {
public:
    PostgresStore(const std::string& uri, std::optional<uint64_t> seed)
        : Repository(seed), pool_(kConnections, [uri] { return std::make_unique<Connection>(uri); }) {
        call(true, [](Connection& c, pqxx::work& w) {
            w.exec_params("SELECT pg_advisory_xact_lock($1)", kMigrationLock);
            w.exec(sql::kCreateVersionTable);
            int version = current_version(c, w);
            for (++version; version <= kSchemaVersion; ++version) {
                for (const std::string& statement : migration(Dialect::Postgres, version)) w.exec(statement);
                w.exec_prepared(c.statement(sql::kSetVersion), version);
            }
            return 0;
        });
    }

    int64_t effect_count() override {
        return call(false, [](Connection& c, pqxx::work& w) { return w.exec_prepared1(c.statement(sql::kCount))[0].as<int64_t>(); });
    }
    int schema_version() override {
        return call(false, [](Connection& c, pqxx::work& w) { return current_version(c, w); });
    }

private:
    static int current_version(Connection& c, pqxx::work& w) {
        return w.exec_prepared1(c.statement(sql::kVersion))[0].as<int>();
    }

    Pool<Connection>::Lease take() {
        try {
            return pool_.take();
        } catch (const pqxx::failure& e) {
            throw StoreError(ErrorKind::Storage, std::string("postgresql: cannot connect: ") + e.what());
        }
    }

    /// Runs `body(connection, transaction)` in one transaction on a pooled connection (committed
    /// when `write`), turning libpqxx's errors into StoreError (a StoreError passes through).
    template <class Body>
    std::invoke_result_t<Body&, Connection&, pqxx::work&> call(bool write, Body&& body) {
        auto lease = take();
        try {
            pqxx::work w(lease->c);
            auto result = body(*lease, w);
            if (write) w.commit();
            return result;
        } catch (const pqxx::broken_connection& e) {
            lease.mark_broken();
            throw StoreError(ErrorKind::Storage, std::string("postgresql: lost the connection: ") + e.what());
        } catch (const pqxx::sql_error& e) {
            throw StoreError(ErrorKind::Storage, std::string("postgresql: ") + e.what());
        } catch (const pqxx::failure& e) {
            lease.mark_broken();
            throw StoreError(ErrorKind::Storage, std::string("postgresql: ") + e.what());
        }
    }

    void do_add_token(const std::string& name, const std::string& hash) override {
        call(true, [&](Connection& c, pqxx::work& w) {
            w.exec_prepared(c.statement(sql::kAddUser), name);
            w.exec_prepared(c.statement(sql::kAddToken), pqxx::binarystring(hash),
                            pqxx::binarystring(hash.substr(0, kTokenLookupBytes)), name);
            return 0;
        });
    }

    std::vector<std::pair<std::string, std::string>> do_token_candidates(const std::string& hash) override {
        return call(false, [&](Connection& c, pqxx::work& w) {
            std::vector<std::pair<std::string, std::string>> out;
            for (const auto& row : w.exec_prepared(c.statement(sql::kTokenCandidates),
                                                   pqxx::binarystring(hash.substr(0, kTokenLookupBytes)))) {
                out.emplace_back(row[0].as<std::string>(), pqxx::binarystring(row[1]).str());
            }
            return out;
        });
    }

    void do_publish(const EffectRecord& r, const std::string& file) override {
        call(true, [&](Connection& c, pqxx::work& w) {
            const auto author = w.exec_prepared(c.statement(sql::kUserId), r.author);
            if (author.empty()) throw StoreError(ErrorKind::NotFound, "no such user: " + r.author);
            for (const std::string& parent : r.parents) {
                if (w.exec_prepared(c.statement(sql::kEffectExists), parent).empty()) {
                    throw StoreError(ErrorKind::NotFound, "parent " + parent + ": no such effect");
                }
            }
            w.exec_prepared(c.statement(sql::kInsertEffect), r.id, r.title, author[0][0].as<int64_t>(), r.effect_class,
                            r.created, pqxx::binarystring(file));
            for (size_t i = 0; i < r.parents.size(); ++i) {
                w.exec_prepared(c.statement(sql::kInsertParent), r.id, static_cast<int64_t>(i), r.parents[i]);
            }
            return 0;
        });
    }

    std::optional<std::string> do_file(const std::string& id) override {
        return call(false, [&](Connection& c, pqxx::work& w) -> std::optional<std::string> {
            const auto rows = w.exec_prepared(c.statement(sql::kFile), id);
            if (rows.empty()) return std::nullopt;
            return pqxx::binarystring(rows[0][0]).str();
        });
    }

    std::optional<EffectRecord> do_record(const std::string& id) override {
        return call(false, [&](Connection& c, pqxx::work& w) -> std::optional<EffectRecord> {
            auto rows = read_records(c, w, w.exec_prepared(c.statement(sql::kRecord), id));
            if (rows.empty()) return std::nullopt;
            return rows.front();
        });
    }

    std::vector<EffectRecord> do_list(const ListQuery& query) override {
        return call(false, [&](Connection& c, pqxx::work& w) {
            const char* q = query.sort == Sort::Top ? sql::kListTop : sql::kListNew;
            return read_records(c, w, w.exec_prepared(c.statement(q), static_cast<int64_t>(query.limit), query.offset));
        });
    }

    std::vector<EffectRecord> do_lineage(const std::string& id) override {
        return call(false, [&](Connection& c, pqxx::work& w) {
            auto rows = read_records(c, w, w.exec_prepared(c.statement(sql::kLineage), id, kMaxLineageDepth,
                                                           static_cast<int64_t>(kMaxLineage)));
            std::reverse(rows.begin(), rows.end());
            return rows;
        });
    }

    std::vector<EffectRecord> do_children(const std::string& id) override {
        return call(false, [&](Connection& c, pqxx::work& w) {
            return read_records(c, w, w.exec_prepared(c.statement(sql::kChildren), id, static_cast<int64_t>(kMaxListLimit)));
        });
    }

    void do_rate(const std::string& id, const std::string& user, int stars) override {
        call(true, [&](Connection& c, pqxx::work& w) {
            if (w.exec_prepared(c.statement(sql::kEffectExists), id).empty()) {
                throw StoreError(ErrorKind::NotFound, "no such effect: " + id);
            }
            const auto user_row = w.exec_prepared(c.statement(sql::kUserId), user);
            if (user_row.empty()) throw StoreError(ErrorKind::NotFound, "no such user: " + user);
            w.exec_prepared(c.statement(sql::kRate), id, user_row[0][0].as<int64_t>(), stars);
            w.exec_prepared(c.statement(sql::kUpdateMean), id, id, id);
            return 0;
        });
    }

    /// The rows of a record query (schema.h's column order), each with its parents, which come
    /// in one more query for all the rows (a round trip per row would cost more than the list).
    static std::vector<EffectRecord> read_records(Connection& c, pqxx::work& w, const pqxx::result& rows) {
        std::vector<EffectRecord> out;
        std::map<std::string, size_t> at;
        std::string ids = "{";  // a text[] literal; gallery ids are hex digits, nothing to quote
        for (const auto& row : rows) {
            EffectRecord r;
            r.id = row[0].as<std::string>();
            r.title = row[1].as<std::string>();
            r.author = row[2].as<std::string>();
            r.effect_class = row[3].as<std::string>();
            r.created = row[4].as<int64_t>();
            r.ratings = row[6].as<int64_t>();
            r.rating = r.ratings > 0 ? static_cast<double>(row[5].as<int64_t>()) / static_cast<double>(r.ratings) : 0.0;
            ids += (out.empty() ? "" : ",") + r.id;
            at.emplace(r.id, out.size());
            out.push_back(std::move(r));
        }
        if (out.empty()) return out;
        ids += "}";
        for (const auto& p : w.exec_prepared(c.statement(kParentsOfRows), ids)) {
            out[at.at(p[0].as<std::string>())].parents.push_back(p[1].as<std::string>());
        }
        return out;
    }

    Pool<Connection> pool_;
};

}  // namespace

std::unique_ptr<Repository> open_postgres(const std::string& uri, std::optional<uint64_t> id_seed) {
    return std::make_unique<PostgresStore>(uri, id_seed);
}

}  // namespace neatfx::gallery
