// A throwaway PostgreSQL cluster for tests: initdb and pg_ctl in a fresh temporary folder,
// listening only on a Unix socket in that folder (no TCP), stopped and removed at the end. As
// root (initdb refuses root) the tools run as the `postgres` account, which owns the folder.
#pragma once

#include <string>

namespace neatfx::gallery::testing {

class PgCluster {
public:
    /// Starts the cluster; on failure error() says why and uri() is "".
    PgCluster();
    ~PgCluster();
    PgCluster(const PgCluster&) = delete;
    PgCluster& operator=(const PgCluster&) = delete;

    /// postgresql:///DB?host=SOCKET_DIR&user=postgres for database `db`.
    std::string uri(const std::string& db = "postgres") const;
    const std::string& error() const { return error_; }
    /// Makes an empty database (fails the calling test if it cannot).
    void create_database(const std::string& name) const;

private:
    std::string dir_, run_as_, error_;
};

}  // namespace neatfx::gallery::testing
