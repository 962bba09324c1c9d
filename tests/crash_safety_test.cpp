// Crash-safe outputs: a bake into a folder of a previous bake, and a bench --out over a stored
// baseline, killed with SIGKILL at many moments, leave each previous file intact or replaced by a
// complete new one, and no partial file beside them (io/files.h: an unnamed temporary file,
// linked and renamed into place once complete).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using test::slurp;

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().filename().string()] = slurp(e.path());
  return out;
}

// Runs pbrcheck with `args` (split on spaces) and kills it after `delay`; returns whether it was
// still running then.
bool runAndKill(const std::vector<std::string>& args, std::chrono::milliseconds delay) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string binary = PBRCHECK_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  int status = 0;
  const bool running = ::waitpid(pid, &status, WNOHANG) == 0;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return running;
}

// Moments from the start of the process to after its end: a fixed list, so that the test runs
// the same way every time, spread over loading, the GPU work and the writing of the files.
const int kDelaysMs[] = {30, 120, 250, 400, 550, 700, 850, 1000, 1200, 1500, 1900, 2500, 4000};

class CrashSafety : public test::TempDirTest {};

TEST_F(CrashSafety, KilledBakeLeavesEveryFileOldOrNewAndNothingElse) {
  const std::vector<std::string> old_args = {
      "bake",    "builtin:sky", "--size", "64",         "--irradiance-source-size",
      "32",      "--samples",   "128",    "--dfg-size", "32",
      "--quiet", "-o"};
  std::vector<std::string> new_args = old_args;
  new_args[7] = "512";  // another sample count: every image differs
  auto run = [&](std::vector<std::string> args, const std::string& out) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    return runPbrcheck(line + path(out)).exit_code;
  };
  ASSERT_EQ(run(old_args, "old"), 0);
  ASSERT_EQ(run(new_args, "new"), 0);
  const auto old_files = contents(dir_ / "old"), new_files = contents(dir_ / "new");
  ASSERT_GE(old_files.size(), 7u);
  int killed = 0, replaced = 0;
  for (int ms : kDelaysMs) {
    const fs::path target = dir_ / ("target_" + std::to_string(ms));
    fs::copy(dir_ / "old", target);
    std::vector<std::string> args = new_args;
    args.push_back(target.string());
    killed += runAndKill(args, std::chrono::milliseconds(ms)) ? 1 : 0;
    const auto now = contents(target);
    EXPECT_EQ(now.size(), old_files.size()) << "a file left beside the outputs, at " << ms << " ms";
    for (const auto& [name, bytes] : now) {
      ASSERT_TRUE(old_files.count(name)) << name << " is not an output, at " << ms << " ms";
      const bool is_old = bytes == old_files.at(name);
      // bake.json holds timings: complete means it parses and names the new sample count.
      const bool is_new = name == "bake.json"
                              ? nlohmann::json::accept(bytes) &&
                                    nlohmann::json::parse(
                                        bytes)["stages"][0]["parameters"]["bake"]["samples"] == 512
                              : bytes == new_files.at(name);
      EXPECT_TRUE(is_old || is_new) << name << " is neither the old file nor a complete new one, "
                                    << "at " << ms << " ms";
      replaced += !is_old && is_new ? 1 : 0;
    }
  }
  EXPECT_GE(killed, 5) << "most kills must land while the bake runs";
  std::cout << killed << " of " << std::size(kDelaysMs) << " kills landed during the bake; "
            << replaced << " files were replaced by complete new ones\n";
}

TEST_F(CrashSafety, KilledBenchLeavesTheBaselineAsItWas) {
  const std::string bench =
      "bench --filter Frame/none/r0.50/640x360 --repetitions 3 --min-time 0.05 --no-lab "
      "--bake-size 32 --out ";
  ASSERT_EQ(runPbrcheck(bench + path("base.json")).exit_code, 0);
  const std::string baseline = slurp(dir_ / "base.json");
  int killed = 0;
  for (int ms : kDelaysMs) {
    std::vector<std::string> args = {"bench",
                                     "--filter",
                                     "Frame/none/r0.50/640x360",
                                     "--repetitions",
                                     "3",
                                     "--min-time",
                                     "0.05",
                                     "--no-lab",
                                     "--bake-size",
                                     "32",
                                     "--out",
                                     path("base.json")};
    const bool was_running = runAndKill(args, std::chrono::milliseconds(ms));
    killed += was_running ? 1 : 0;
    const std::string now = slurp(dir_ / "base.json");
    if (was_running) {
      EXPECT_TRUE(now == baseline || nlohmann::json::accept(now)) << "at " << ms << " ms";
    }
    EXPECT_TRUE(nlohmann::json::accept(now)) << "base.json is not complete JSON at " << ms << " ms";
    EXPECT_EQ(contents(dir_).size(), 1u) << "only base.json, at " << ms << " ms";
  }
  EXPECT_GE(killed, 5);
}

}  // namespace
}  // namespace pbrcheck
