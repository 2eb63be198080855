// The throwaway PostgreSQL cluster of the gallery tests (pg_cluster.h).
#include "tests/gallery/pg_cluster.h"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <pqxx/pqxx>

namespace neatfx::gallery::testing {

namespace {

std::string read_all(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

PgCluster::PgCluster() {
    char tmpl[] = "/tmp/neatfx-pg-XXXXXX";
    if (mkdtemp(tmpl) == nullptr) {
        error_ = "mkdtemp failed";
        return;
    }
    dir_ = tmpl;
    if (geteuid() == 0) {
        const passwd* pw = getpwnam("postgres");
        if (pw == nullptr || chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0) {
            error_ = "running as root and there is no postgres account to run initdb as";
            return;
        }
        run_as_ = "runuser -u postgres -- ";
    }
    const std::string bin = NEATFX_PG_BINDIR;
    const std::string data = dir_ + "/data";
    const std::string init = run_as_ + bin + "/initdb -D " + data + " -A trust -U postgres -E UTF8 --no-sync >" +
                             dir_ + "/initdb.log 2>&1";
    if (std::system(init.c_str()) != 0) {
        error_ = "initdb failed: " + read_all(dir_ + "/initdb.log");
        return;
    }
    // fsync off: a test cluster needs no durability, and it keeps the tests fast.
    const std::string start = run_as_ + bin + "/pg_ctl -D " + data + " -l " + dir_ + "/server.log -w -t 60 -o \"-c listen_addresses='' -k " +
                              dir_ + " -c fsync=off\" start >" + dir_ + "/pg_ctl.log 2>&1";
    if (std::system(start.c_str()) != 0) {
        error_ = "pg_ctl start failed: " + read_all(dir_ + "/pg_ctl.log") + read_all(dir_ + "/server.log");
    }
}

PgCluster::~PgCluster() {
    if (dir_.empty()) return;
    const std::string stop = run_as_ + std::string(NEATFX_PG_BINDIR) + "/pg_ctl -D " + dir_ + "/data -m immediate -w stop >/dev/null 2>&1";
    if (error_.empty() && std::system(stop.c_str()) != 0) std::fprintf(stderr, "pg_ctl stop failed in %s\n", dir_.c_str());
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

std::string PgCluster::uri(const std::string& db) const {
    if (!error_.empty() || dir_.empty()) return "";
    return "postgresql:///" + db + "?host=" + dir_ + "&user=postgres";
}

void PgCluster::create_database(const std::string& name) const {
    ASSERT_TRUE(error_.empty()) << error_;
    pqxx::connection c(uri());
    pqxx::nontransaction w(c);
    w.exec("CREATE DATABASE " + w.quote_name(name));
}

}  // namespace neatfx::gallery::testing
