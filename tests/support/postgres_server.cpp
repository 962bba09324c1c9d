#include "tests/support/postgres_server.h"

#include <pwd.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>
#include <vector>

#include "io/child_process.h"
#include "tests/support/daemons.h"

namespace pbrcheck::test {
namespace {

namespace fs = std::filesystem;

// The newest of Debian's /usr/lib/postgresql/VERSION/bin, or $PBRCHECK_PG_BIN.
fs::path postgresBin() {
  if (const char* env = std::getenv("PBRCHECK_PG_BIN")) return env;
  fs::path best;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/usr/lib/postgresql", ec))
    if (fs::exists(e.path() / "bin" / "initdb") && e.path() > best.parent_path())
      best = e.path() / "bin";
  return best;
}

}  // namespace

std::unique_ptr<PostgresServer> PostgresServer::start(std::string& why_not) {
  std::unique_ptr<PostgresServer> s(new PostgresServer);
  s->bin_ = postgresBin();
  if (s->bin_.empty()) {
    why_not =
        "no PostgreSQL server here (/usr/lib/postgresql/*/bin/initdb; apt install postgresql)";
    return nullptr;
  }
  char tmpl[] = "/tmp/pbrcheck-pg-XXXXXX";
  if (!::mkdtemp(tmpl)) {
    why_not = "cannot make a temporary folder";
    return nullptr;
  }
  s->root_ = tmpl;
  s->as_nobody_ = ::geteuid() == 0;
  if (s->as_nobody_) {
    const passwd* nobody = ::getpwnam("nobody");
    if (!nobody || ::chown(tmpl, nobody->pw_uid, nobody->pw_gid) != 0) {
      why_not = "running as root, and cannot hand a folder to user nobody for the server";
      return nullptr;
    }
  }
  std::ofstream(s->root_ / "password") << kPassword << "\n";
  auto run = [&](std::vector<std::string> argv) {
    if (s->as_nobody_)
      argv.insert(argv.begin(),
                  {"setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups", "--"});
    return runCapturingOutput(argv);
  };
  const std::string data = (s->root_ / "data").string();
  ChildOutcome init = run({(s->bin_ / "initdb").string(), "-D", data, "-U", kUser,
                           "--pwfile=" + (s->root_ / "password").string(), "--auth-local=trust",
                           "--auth-host=scram-sha-256", "--locale=C", "-E", "UTF8", "--no-sync"});
  if (!init.started || init.status != 0) {
    why_not = "initdb failed: " + init.output.substr(0, 400);
    return nullptr;
  }
  for (int attempt = 0; attempt < 3 && !s->pid_; ++attempt) {
    s->port_ = freePort();
    const std::string options = "-p " + std::to_string(s->port_) + " -k " + s->root_.string() +
                                " -c listen_addresses=127.0.0.1 -c fsync=off";
    ChildOutcome up =
        run({(s->bin_ / "pg_ctl").string(), "-D", data, "-l", (s->root_ / "server.log").string(),
             "-o", options, "-w", "-t", "60", "start"});
    std::ifstream pidfile(s->root_ / "data" / "postmaster.pid");
    pid_t pid = 0;
    if (up.started && up.status == 0 && (pidfile >> pid) && alive(pid)) s->pid_ = pid;
    if (!s->pid_) why_not = "pg_ctl start failed: " + up.output.substr(0, 400);
  }
  if (!s->pid_) return nullptr;
  why_not.clear();
  return s;
}

std::string PostgresServer::createDatabase(const std::string& name, std::string& why_not) const {
  std::vector<std::string> argv = {(bin_ / "createdb").string(), "-h", root_.string(), "-p",
                                   std::to_string(port_),        "-U", kUser,          name};
  if (as_nobody_)
    argv.insert(argv.begin(),
                {"setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups", "--"});
  const ChildOutcome c = runCapturingOutput(argv);
  if (!c.started || c.status != 0) {
    why_not = "createdb " + name + " failed: " + c.output.substr(0, 400);
    return "";
  }
  return name;
}

std::string PostgresServer::url(const std::string& database, const std::string& password) const {
  return std::string("postgresql://") + kUser + ":" + password +
         "@127.0.0.1:" + std::to_string(port_) + "/" + database;
}

PostgresServer::~PostgresServer() {
  if (pid_) {
    std::vector<std::string> argv = {(bin_ / "pg_ctl").string(),
                                     "-D",
                                     (root_ / "data").string(),
                                     "-m",
                                     "immediate",
                                     "-w",
                                     "-t",
                                     "30",
                                     "stop"};
    if (as_nobody_)
      argv.insert(argv.begin(),
                  {"setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups", "--"});
    runCapturingOutput(argv);
    if (alive(pid_)) ::kill(pid_, SIGKILL);  // by pid, whatever pg_ctl did
    for (int i = 0; i < 200 && alive(pid_); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::error_code ec;
  if (!root_.empty()) fs::remove_all(root_, ec);
}

}  // namespace pbrcheck::test
