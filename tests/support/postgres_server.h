// A real PostgreSQL server for a test (Debian's postgresql): initdb and pg_ctl in a temporary
// folder, as an unprivileged user (initdb refuses root: as root, the server runs as `nobody`
// through setpriv), listening on 127.0.0.1 on a free port with password (SCRAM) authentication.
// Stopped by pg_ctl and then by the postmaster's pid, and its folder removed, when the object
// goes. Where it cannot start, start() says why: the test skips with that reason.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>

namespace pbrcheck::test {

class PostgresServer {
 public:
  static constexpr const char* kUser = "pbrcheck";
  static constexpr const char* kPassword = "pbrcheck-test-secret";

  // The server, or null with `why_not` set.
  static std::unique_ptr<PostgresServer> start(std::string& why_not);
  ~PostgresServer();
  PostgresServer(const PostgresServer&) = delete;
  PostgresServer& operator=(const PostgresServer&) = delete;

  // A new, empty database (createdb), or "" with `why_not` set.
  std::string createDatabase(const std::string& name, std::string& why_not) const;
  // postgresql://pbrcheck:PASSWORD@127.0.0.1:PORT/DATABASE
  std::string url(const std::string& database, const std::string& password = kPassword) const;
  int port() const { return port_; }
  pid_t pid() const { return pid_; }

 private:
  PostgresServer() = default;
  std::filesystem::path root_, bin_;
  int port_ = 0;
  pid_t pid_ = 0;
  bool as_nobody_ = false;
};

}  // namespace pbrcheck::test
