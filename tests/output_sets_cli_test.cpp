// Nothing lost, nothing mixed (issue 13, item 1): `bake`, `render --check`, `validate --out`,
// `report` and `bench --out`, killed at several moments of a run, raced by a second writer, or
// given a full disk, leave their destination holding exactly one complete set from one run (the
// previous one or the new one), and nothing beside it once a later run has passed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Command {
  std::string name;
  std::string args;  // {dest} is the destination
  bool folder;       // an output set (else one file)
};

const std::string kBake =
    "bake builtin:sky --quiet --size 32 --dfg-size 32 --dfg-samples 256 --irradiance-size 8 "
    "--irradiance-source-size 16 -o {dest}";

std::vector<Command> commands() {
  return {
      {"bake", kBake, true},
      {"render", "render --width 64 --height 36 --bake-size 32 --check --quiet -o {dest}", true},
      {"validate", "validate --count 2000 --no-ibl --quiet --out {dest}", true},
      {"report", "report {input} -o {dest} --quiet", true},
      {"bench",
       "bench --filter Frame/none/r0.50/640x360 --repetitions 2 --min-time 0 --bake-size 32 "
       "--no-lab --out {dest}",
       false}};
}

std::string replaced(std::string s, const std::string& key, const std::string& value) {
  for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  return s;
}

class OutputSetsCli : public test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    fs::create_directories(dir_ / "tmp");
  }

  std::string argsOf(const Command& c, const fs::path& dest) const {
    return replaced(replaced(c.args, "{dest}", dest.string()), "{input}", input().string());
  }
  // A validate result for `report` to read, made once per test.
  fs::path input() const {
    const fs::path in = dir_ / "input";
    if (!fs::exists(in)) {
      EXPECT_EQ(test::runPbrcheck("validate --count 2000 --no-ibl --quiet --out " + in.string())
                    .exit_code,
                0);
    }
    return in;
  }

  void clearTmp() const {
    for (const auto& e : fs::directory_iterator(dir_ / "tmp")) fs::remove_all(e.path());
  }

  // pbrcheck started in the background (exec'd by the shell: its pid is the shell's).
  pid_t start(const std::string& args) const {
    const std::string line = "TMPDIR=" + (dir_ / "tmp").string() + " exec " + PBRCHECK_BINARY +
                             " " + args + " >/dev/null 2>&1";
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  }
  static int wait(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  // What a destination holds: each file's name and content.
  static std::map<std::string, std::string> contents(const fs::path& dest) {
    std::map<std::string, std::string> out;
    if (fs::is_regular_file(dest)) return {{"", test::slurp(dest)}};
    for (const auto& e : fs::recursive_directory_iterator(dest))
      if (e.is_regular_file()) out[fs::relative(e.path(), dest).string()] = test::slurp(e.path());
    return out;
  }
  static std::set<std::string> names(const std::map<std::string, std::string>& c) {
    std::set<std::string> out;
    for (const auto& [name, _] : c) out.insert(name);
    return out;
  }
  // One complete set: the names of a complete run, and its JSON and marker whole.
  static void expectOneCompleteSet(const fs::path& dest, const std::set<std::string>& expected,
                                   const std::string& when) {
    ASSERT_TRUE(fs::exists(dest)) << when;
    const auto c = contents(dest);
    EXPECT_EQ(names(c), expected) << when;
    for (const auto& [name, text] : c) {
      if (name.empty() || fs::path(name).extension() == ".json" || name == ".pbrcheck-output") {
        EXPECT_TRUE(nlohmann::json::accept(text)) << when << ": " << name << " is not whole";
      }
    }
  }
  // The writer's pid in a staging folder's or temporary file's name (.NAME.tmp-PID-N,
  // NAME.tmp-PID-N), or 0.
  static pid_t writerOf(const std::string& name) {
    const size_t at = name.find(".tmp-");
    return at == std::string::npos ? 0 : std::atoi(name.c_str() + at + 5);
  }
  // Beside the destination: no staging folder or temporary file but those of the writers in
  // `killed` (by SIGKILL: theirs are removed by the next writer that gets as far as its output,
  // which a run stopped early does not); the other commands' destinations and the test's own
  // folders are there too.
  void expectNothingBeside(const fs::path& dest, const std::string& when,
                           const std::set<pid_t>& killed = {}) const {
    for (const auto& e : fs::directory_iterator(dest.parent_path())) {
      const std::string n = e.path().filename().string();
      if (killed.count(writerOf(n))) continue;
      EXPECT_TRUE(n[0] != '.' && n.find(".tmp") == std::string::npos) << when << ": left " << n;
    }
    EXPECT_TRUE(fs::is_empty(dir_ / "tmp")) << when << ": $TMPDIR not empty";
  }
};

// Killed at moments spread over a run (SIGTERM and SIGKILL in turn): the destination holds the
// previous set or the new one, whole.
TEST_F(OutputSetsCli, ARunKilledAtAnyMomentLeavesOneCompleteSet) {
  for (const Command& c : commands()) {
    const fs::path dest = dir_ / (c.folder ? c.name : c.name + ".json");
    const auto t0 = Clock::now();
    ASSERT_EQ(wait(start(argsOf(c, dest))), 0) << c.name;
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::set<std::string> expected = names(contents(dest));
    std::set<pid_t> killed;  // the writers killed by SIGKILL so far
    for (int k = 0; k < 6; ++k) {
      const int sig = k % 2 ? SIGKILL : SIGTERM;
      const double at = seconds * (0.15 + 0.2 * k);
      const std::string when =
          c.name + " killed by signal " + std::to_string(sig) + " at " + std::to_string(at) + " s";
      // What a SIGKILL left in $TMPDIR (bench's run file) cannot be cleaned by the killed
      // process; cleared so that each SIGTERM is judged on what it leaves itself.
      if (sig == SIGTERM) clearTmp();
      const pid_t pid = start(argsOf(c, dest));
      std::this_thread::sleep_for(std::chrono::duration<double>(at));
      ::kill(pid, sig);
      wait(pid);
      expectOneCompleteSet(dest, expected, when + " (pid " + std::to_string(pid) + ")");
      if (sig == SIGKILL) killed.insert(pid);
      if (sig == SIGTERM)
        expectNothingBeside(dest, when + " (pid " + std::to_string(pid) + ")", killed);
    }
    clearTmp();
    ASSERT_EQ(wait(start(argsOf(c, dest))), 0) << c.name;
    expectOneCompleteSet(dest, expected, c.name + " after the kills");
    expectNothingBeside(dest, c.name + " after the kills");  // a dead writer's staging removed
  }
}

// Two writers to one destination at once: both succeed, and it holds one of their sets, whole.
TEST_F(OutputSetsCli, TwoWritersAtOnceLeaveOneWritersWholeSet) {
  for (const Command& c : commands()) {
    if (c.name == "bench") continue;  // one file: written by rename, whole by construction
    const fs::path dest = dir_ / c.name;
    ASSERT_EQ(wait(start(argsOf(c, dest))), 0) << c.name;
    const std::set<std::string> expected = names(contents(dest));
    for (int round = 0; round < 2; ++round) {
      const pid_t a = start(argsOf(c, dest)), b = start(argsOf(c, dest));
      EXPECT_EQ(wait(a), 0) << c.name;
      EXPECT_EQ(wait(b), 0) << c.name;
      expectOneCompleteSet(dest, expected, c.name + " raced");
      expectNothingBeside(dest, c.name + " raced");
    }
  }
}

// A small tmpfs, filled: every command fails with exit 2 and the reason, and the previous set is
// there as it was. Needs root (mount); skipped with the reason otherwise.
TEST_F(OutputSetsCli, AFullDiskLeavesThePreviousSetAsItWas) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root (CI runs the suite as root)";
  const fs::path disk = dir_ / "disk";
  fs::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=16m") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{disk};
  const std::string in = input().string();  // on the real disk
  for (const Command& c : commands()) {
    const fs::path dest = disk / (c.folder ? c.name : c.name + ".json");
    ASSERT_EQ(wait(start(argsOf(c, dest))), 0) << c.name;
    const auto before = contents(dest);
    {  // fill what is left
      std::ofstream filler(disk / "filler", std::ios::binary | std::ios::app);
      const std::string block(1 << 16, 'x');
      while (filler.write(block.data(), block.size())) filler.flush();
    }
    const auto r = test::runPbrcheck(argsOf(c, dest), "TMPDIR=" + (dir_ / "tmp").string());
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(contents(dest), before) << c.name << ": the previous set changed";
    for (const auto& e : fs::directory_iterator(disk)) {
      const std::string n = e.path().filename().string();
      EXPECT_TRUE(e.path() == dest || n == "filler" || n.find(".json") != std::string::npos ||
                  fs::exists(e.path() / ".pbrcheck-output"))
          << c.name << ": left " << n;
    }
    fs::remove(disk / "filler");
  }
}

}  // namespace
}  // namespace pbrcheck
