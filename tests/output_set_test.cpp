// Output sets (io/output_set.h): a folder of results is replaced as a whole or not at all, only
// when pbrcheck wrote it, and two writers leave one writer's whole set; the paths of
// io/exit_cleanup.h are removed when a signal ends the process.
#include "io/output_set.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include "io/error.h"
#include "io/exit_cleanup.h"
#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

class OutputSetTest : public test::TempDirTest {
 protected:
  // A set of `files` files, each holding `id`, committed to `dest`.
  void writeSet(const std::string& dest, const std::string& id, int files = 3) {
    OutputSet set(dest, "-o", "test");
    for (int k = 0; k < files; ++k)
      std::ofstream(set.staging() / (std::string("f") + std::to_string(k))) << id;
    set.commit();
  }
  // The names in `dir` (the marker included).
  std::set<std::string> names(const fs::path& dir) const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
    return out;
  }
};

TEST_F(OutputSetTest, CommitPutsTheWholeSetInPlaceAndNothingBesideIt) {
  writeSet(path("out"), "a");
  EXPECT_EQ(names(dir_ / "out"), (std::set<std::string>{"f0", "f1", "f2", kMarkerFile}));
  EXPECT_EQ(names(dir_), (std::set<std::string>{"out"})) << "no staging folder left";
}

TEST_F(OutputSetTest, ASetNotCommittedLeavesTheDestinationAsItWas) {
  writeSet(path("out"), "a", 2);
  {
    OutputSet set(path("out"), "-o", "test");
    std::ofstream(set.staging() / "f0") << "b";
    std::ofstream(set.staging() / "extra") << "b";
  }  // an error before commit(): the set is dropped
  EXPECT_EQ(names(dir_ / "out"), (std::set<std::string>{"f0", "f1", kMarkerFile}));
  EXPECT_EQ(test::slurp(dir_ / "out" / "f0"), "a");
  EXPECT_EQ(names(dir_), (std::set<std::string>{"out"}));
}

TEST_F(OutputSetTest, ASecondSetReplacesTheFirstAsAWhole) {
  writeSet(path("out"), "a", 3);
  writeSet(path("out"), "b", 1);
  EXPECT_EQ(names(dir_ / "out"), (std::set<std::string>{"f0", kMarkerFile})) << "f1, f2 are gone";
  EXPECT_EQ(test::slurp(dir_ / "out" / "f0"), "b");
  EXPECT_EQ(names(dir_), (std::set<std::string>{"out"}));
}

TEST_F(OutputSetTest, AFolderPbrcheckDidNotWriteIsRefusedAndKept) {
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "index.html") << "my own page";
  try {
    OutputSet set(path("mine"), "-o", "test");
    FAIL() << "accepted a folder pbrcheck did not write";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mine"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not written by pbrcheck"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::slurp(dir_ / "mine" / "index.html"), "my own page");
  fs::create_directories(dir_ / "empty");
  EXPECT_NO_THROW(writeSet(path("empty"), "a")) << "an empty folder is taken";
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(OutputSet(path("file"), "-o", "test"), InputError) << "a file is not a folder";
  EXPECT_THROW(OutputSet(path("none/out"), "-o", "test"), InputError) << "no parent";
}

TEST_F(OutputSetTest, ATrailingSlashOrDotNamesTheSameFolder) {
  writeSet(path("new") + "/", "a");
  EXPECT_TRUE(fs::exists(dir_ / "new" / "f0"));
  writeSet(path("new") + "/.", "b");
  EXPECT_EQ(test::slurp(dir_ / "new" / "f0"), "b");
  EXPECT_EQ(names(dir_), (std::set<std::string>{"new"}));
}

TEST_F(OutputSetTest, TheWorkingFolderIsRefusedWithAReason) {
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  try {
    OutputSet set(".", "-o", "test");
    ADD_FAILURE() << "took the working folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("working folder"), std::string::npos) << e.what();
  }
  fs::current_path(before);
}

// Two writers staged at once: both commit, the folder holds the last one's set, whole.
TEST_F(OutputSetTest, TwoWritersBothCommitAndTheFolderHoldsOneWholeSet) {
  writeSet(path("out"), "0", 4);
  OutputSet a(path("out"), "-o", "test"), b(path("out"), "-o", "test");
  for (int k = 0; k < 2; ++k)
    std::ofstream(a.staging() / (std::string("a") + std::to_string(k))) << "a";
  std::ofstream(b.staging() / "b0") << "b";
  a.commit();
  b.commit();
  EXPECT_EQ(names(dir_ / "out"), (std::set<std::string>{"b0", kMarkerFile}));
  EXPECT_EQ(names(dir_), (std::set<std::string>{"out"}));
}

// Writers in threads, and a reader that opens the folder and reads every file through it: each
// read sees the files of one set only.
TEST_F(OutputSetTest, AReaderNeverSeesAMixOfTwoSets) {
  writeSet(path("out"), "0", 8);
  std::atomic<bool> done{false};
  std::atomic<int> mixed{0}, reads{0};
  std::thread reader([&] {
    while (!done) {
      const int dir = ::open(path("out").c_str(), O_RDONLY | O_DIRECTORY);
      if (dir < 0) continue;
      std::set<std::string> ids;
      for (int k = 0; k < 8; ++k) {
        const int f = ::openat(dir, (std::string("f") + std::to_string(k)).c_str(), O_RDONLY);
        if (f < 0) continue;
        char c = 0;
        if (::read(f, &c, 1) == 1) ids.insert(std::string(1, c));
        ::close(f);
      }
      ::close(dir);
      mixed += ids.size() > 1;
      ++reads;
    }
  });
  std::vector<std::thread> writers;
  for (int w = 1; w <= 3; ++w)
    writers.emplace_back([&, w] {
      for (int k = 0; k < 30; ++k) writeSet(path("out"), std::to_string(w), 8);
    });
  for (auto& t : writers) t.join();
  done = true;
  reader.join();
  EXPECT_EQ(mixed, 0) << "of " << reads << " reads";
  EXPECT_GT(reads, 0);
  EXPECT_EQ(names(dir_), (std::set<std::string>{"out"}));
}

// A writer killed by SIGKILL leaves its staging folder; the next writer of the folder removes it.
TEST_F(OutputSetTest, TheStagingFolderOfADeadWriterIsRemovedByTheNext) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a pid that no process has now
  const fs::path stale = dir_ / (std::string(".out.tmp-") + std::to_string(child) + "-0");
  fs::create_directories(stale / "images");
  std::ofstream(stale / "images" / "half.png") << "half";
  writeSet(path("out"), "a");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(names(dir_), (std::set<std::string>{"out"}));
}

// SIGTERM, SIGINT and SIGHUP: the registered paths go, and the signal still ends the process.
TEST_F(OutputSetTest, ASignalRemovesTheRegisteredPathsAndEndsTheProcess) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const fs::path staged = dir_ / (std::string("staged") + std::to_string(sig));
    const pid_t child = ::fork();
    if (child == 0) {
      RemovedOnExit removed(staged);
      fs::create_directories(staged / "a" / "b");
      std::ofstream(staged / "a" / "b" / "c") << "c";
      std::ofstream(staged / "d") << "d";
      ::raise(sig);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
    EXPECT_FALSE(fs::exists(staged)) << "signal " << sig;
  }
}

// A registered folder is removed whatever moment the signal comes, during its owner's own removal
// of it included: a writer that makes and removes a folder over and over, killed at 24 moments.
TEST_F(OutputSetTest, ASignalDuringTheOwnersRemovalStillRemovesTheFolder) {
  for (int k = 0; k < 24; ++k) {
    const fs::path staged = dir_ / ("cycled" + std::to_string(k));
    const pid_t child = ::fork();
    if (child == 0) {
      for (;;) {
        RemovedOnExit removed(staged);
        fs::create_directories(staged / "images");
        for (int i = 0; i < 64; ++i) std::ofstream(staged / "images" / std::to_string(i)) << i;
      }  // ~RemovedOnExit: the removal, a good part of each cycle
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5 + 3 * k));
    ::kill(child, SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "kill " << k;
    EXPECT_FALSE(fs::exists(staged)) << "kill " << k << " left " << staged.filename();
  }
}

}  // namespace
}  // namespace pbrcheck
