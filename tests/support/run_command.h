// Runs the pbrcheck binary as a user would, capturing its exit code and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pbrcheck::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `env` is prepended to the command line ("VAR=value "); arguments are passed to /bin/sh as is.
inline CommandResult runPbrcheck(const std::string& args, const std::string& env = "") {
  static std::atomic<int> calls{0};  // commands may run at once from several threads
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pbrcheck_cmd_" + std::to_string(::getpid()) + "_" + std::to_string(calls++));
  std::filesystem::create_directories(dir);
  const std::string cmd = env + " " + PBRCHECK_BINARY + " " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace pbrcheck::test
