// A helper program run by pbrcheck (io/child_process.h): its output and exit status come back, and
// it does not outlive pbrcheck, however pbrcheck ends, to write again into a staging folder that
// the cleanup removed (the plot script of `report`, issue 13 item 1).
#include "io/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "io/exit_cleanup.h"
#include "support/fixtures.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class ChildProcessTest : public test::TempDirTest {
 protected:
  // A helper that rewrites `staged`/x/y every 10 ms until it is stopped.
  std::vector<std::string> rewriter(const fs::path& staged) const {
    const std::string s = staged.string();
    return {"/bin/sh", "-c",
            "while :; do mkdir -p '" + s + "/x'; echo y > '" + s + "/x/y'; sleep 0.01; done"};
  }
  // A process that stages `staged`, runs the rewriter in it, and is ended by `sig` from outside.
  void endWriterBy(int sig, const fs::path& staged) const {
    const pid_t writer = ::fork();
    if (writer == 0) {
      RemovedOnExit removed(staged);
      runCapturingOutput(rewriter(staged));
      ::_exit(0);  // not reached: the rewriter never ends
    }
    for (int k = 0; k < 3000 && !fs::exists(staged / "x" / "y"); ++k)
      std::this_thread::sleep_for(10ms);
    ASSERT_TRUE(fs::exists(staged / "x" / "y")) << "the rewriter never started";
    ::kill(writer, sig);
    int status = 0;
    ::waitpid(writer, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig);
  }
};

TEST_F(ChildProcessTest, OutputAndExitStatusComeBack) {
  const ChildOutcome r = runCapturingOutput({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_TRUE(r.started);
  ASSERT_TRUE(WIFEXITED(r.status));
  EXPECT_EQ(WEXITSTATUS(r.status), 3);
  EXPECT_EQ(r.output, "out\nerr\n");
}

TEST_F(ChildProcessTest, AProgramThatCannotRunIsNotStarted) {
  const ChildOutcome r = runCapturingOutput({(dir_ / "no-such-program").string()});
  EXPECT_FALSE(r.started);
}

TEST_F(ChildProcessTest, ArgumentsReachTheProgramWithoutAShell) {
  const ChildOutcome r = runCapturingOutput({"/bin/echo", "a b", "$HOME", "'c'"});
  EXPECT_EQ(r.output, "a b $HOME 'c'\n");
}

// SIGTERM: the handler kills the helper's process group before it removes the staging folder, so
// nothing writes there afterwards.
TEST_F(ChildProcessTest, ASignalKillsTheHelperBeforeTheStagingFolderIsRemoved) {
  const fs::path staged = dir_ / "staged";
  endWriterBy(SIGTERM, staged);
  EXPECT_FALSE(fs::exists(staged)) << "removed by the handler";
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(fs::exists(staged)) << "written again after the cleanup: the helper outlived it";
}

// SIGKILL runs no handler: the kernel kills the helper with its parent (PR_SET_PDEATHSIG), so the
// next writer can remove the dead writer's staging folder for good.
TEST_F(ChildProcessTest, TheHelperDiesWithAProcessKilledBySigkill) {
  const fs::path staged = dir_ / "staged";
  endWriterBy(SIGKILL, staged);
  std::this_thread::sleep_for(100ms);  // the last `sleep 0.01` of the loop ends
  fs::remove_all(staged);
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(fs::exists(staged)) << "written again: the helper outlived a SIGKILL";
}

}  // namespace
}  // namespace pbrcheck
