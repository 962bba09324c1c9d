// Output paths as a hostile user gives them (issue 13, items 2, 8, 13 and 14): a folder of one's
// own is never replaced, a trailing slash or "." names the folder it names, a bad output path is
// refused before any work, and each refusal says what is wrong in words that fit.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

const std::string kRender = "render --width 32 --height 18 --bake-size 32 --quiet -o ";
const std::string kValidate = "validate --count 1000 --no-ibl --no-frame --quiet ";

class OutputsCli : public test::TempDirTest {
 protected:
  // A validate result to report on.
  std::string result() {
    if (!fs::exists(dir_ / "result")) {
      EXPECT_EQ(runPbrcheck(kValidate + "--out " + path("result")).exit_code, 0);
    }
    return path("result");
  }
};

// report -o once deleted every other file of a folder that held an index.html.
TEST_F(OutputsCli, AFolderOfOnesOwnIsNeverReplaced) {
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "index.html") << "my page";
  std::ofstream(dir_ / "mine" / "notes.txt") << "my notes";
  for (const std::string& command :
       {"report " + result() + " --quiet -o ", kRender, kValidate + "--out "}) {
    const auto r = runPbrcheck(command + path("mine"));
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find("was not written by pbrcheck"), std::string::npos) << r.err;
    EXPECT_EQ(test::slurp(dir_ / "mine" / "notes.txt"), "my notes") << command;
    EXPECT_EQ(test::slurp(dir_ / "mine" / "index.html"), "my page") << command;
  }
  // A report pbrcheck wrote is replaced.
  ASSERT_EQ(runPbrcheck("report " + result() + " --quiet -o " + path("report")).exit_code, 0);
  EXPECT_EQ(runPbrcheck("report " + result() + " --quiet -o " + path("report")).exit_code, 0);
}

// "new/", "existing/" and "out/." name the folders they name.
TEST_F(OutputsCli, ATrailingSlashNamesTheFolder) {
  EXPECT_EQ(runPbrcheck(kRender + path("frame") + "/").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "frame" / "render.json"));
  EXPECT_EQ(runPbrcheck(kRender + path("frame") + "/.").exit_code, 0);
  EXPECT_EQ(runPbrcheck(kValidate + "--out " + path("v") + "/").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "v" / "validate.json"));
  for (int k = 0; k < 2; ++k) {  // new, then existing
    const auto r = runPbrcheck("report " + result() + " --quiet -o " + path("report") + "/");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "report" / "index.html"));
  }
}

// "-o ." would swap the working folder away: refused with the reason, nothing written.
TEST_F(OutputsCli, TheWorkingFolderIsRefusedWithAReason) {
  const std::string cd = "cd " + dir_.string() + " && ";
  const auto r = runPbrcheck(kRender + ".", cd);  // in the test's folder: nothing else at stake
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is the working folder"), std::string::npos) << r.err;
  const auto report = runPbrcheck("report " + result() + " -o .", cd);
  EXPECT_EQ(report.exit_code, 2) << report.err;
  EXPECT_EQ(report.err.find("internal error"), std::string::npos) << report.err;
}

// validate --json naming a folder, and --out naming a file, fail before the run, not after it.
TEST_F(OutputsCli, ABadOutputPathIsRefusedBeforeAnyWork) {
  fs::create_directories(dir_ / "folder");
  std::ofstream(dir_ / "file") << "x";
  const auto json = runPbrcheck("validate --count 1000000 --json " + path("folder"));
  EXPECT_EQ(json.exit_code, 2) << json.err;
  EXPECT_NE(json.err.find("it is a folder"), std::string::npos) << json.err;
  EXPECT_EQ(json.out.find("BRDF"), std::string::npos) << "refused before the run: " << json.out;
  const auto out = runPbrcheck("validate --count 1000000 --out " + path("file"));
  EXPECT_EQ(out.exit_code, 2) << out.err;
  EXPECT_NE(out.err.find("exists and is not a folder"), std::string::npos) << out.err;
  EXPECT_EQ(out.out.find("BRDF"), std::string::npos) << "refused before the run: " << out.out;
  const auto bench = runPbrcheck("bench --filter Frame/none/r0.50/640x360 --out " + path("folder"));
  EXPECT_EQ(bench.exit_code, 2) << bench.err;
  EXPECT_NE(bench.err.find("it is a folder"), std::string::npos) << bench.err;
}

// Words that fit: a symbolic link loop among results, a bake size render cannot use.
TEST_F(OutputsCli, RefusalsSayWhatIsWrong) {
  fs::create_directories(dir_ / "loop");
  fs::create_symlink("a.json", dir_ / "loop" / "b.json");
  fs::create_symlink("b.json", dir_ / "loop" / "a.json");
  const auto loop = runPbrcheck("report " + path("loop") + " -o " + path("report"));
  EXPECT_EQ(loop.exit_code, 2) << loop.err;
  EXPECT_NE(loop.err.find("Too many levels of symbolic links"), std::string::npos) << loop.err;
  EXPECT_EQ(loop.err.find("internal error"), std::string::npos) << loop.err;
  const auto small = runPbrcheck("render --bake-size 8 --quiet -o " + path("frame"));
  EXPECT_EQ(small.exit_code, 2) << small.err;
  EXPECT_NE(small.err.find("--bake-size 8: the renderer's 5 prefiltered levels need a bake size "
                           "of at least 16"),
            std::string::npos)
      << small.err;
}

// render on a read-only file system said "No such file or directory". Needs root (mount).
TEST_F(OutputsCli, AReadOnlyFileSystemIsNamedAsSuch) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root (CI runs the suite as root)";
  const fs::path ro = dir_ / "ro";
  fs::create_directories(ro);
  if (::mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=1m") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const auto r = runPbrcheck(kRender + (ro / "frame").string());
  ::umount2(ro.c_str(), MNT_DETACH);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pbrcheck
