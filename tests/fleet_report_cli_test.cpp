// The fleet page (docs/REPORTS.md, "A fleet"): two real drivers of this machine, llvmpipe and
// zink over lavapipe, write into one results store, and `report --store` shows them side by side:
// a column each, every check's verdict, the equivalence rows whose ULP differ, frame cost with
// intervals; three result folders give the same page with the frames and their differences;
// --select picks runs, and a bad selection is exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>

#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using test::slurp;
using ::testing::HasSubstr;
using ::testing::Not;

class FleetReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("pbrcheck_fleet_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const std::string driver : {"llvmpipe", "zink"}) {
      const std::string common = " --driver " + driver + " --store " + url();
      auto r = runPbrcheck("validate --count 5000 --no-ibl --quiet --out " + path(driver) + common);
      ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
      r = runPbrcheck(
          "bench --filter 'Frame/none/r0.50/640x360' --repetitions 6 --min-time 0.01 --no-lab "
          "--bake-size 32" +
          common);
      ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  static std::string url() { return "sqlite:" + path("fleet.db"); }
  static fs::path dir_;
};
fs::path FleetReport::dir_;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(FleetReport, TheStoreOfTwoDriversIsShownSideBySide) {
  const auto r = runPbrcheck("report --store " + url() + " -o " + path("report"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("over 2 columns"));
  const std::string html = slurp(dir_ / "report" / "index.html");
  EXPECT_THAT(html, HasSubstr("Fleet: 2 GPUs and drivers"));
  EXPECT_THAT(html, HasSubstr("llvmpipe (LLVM"));
  EXPECT_THAT(html, HasSubstr("zink"));
  EXPECT_THAT(html, HasSubstr("pass "));  // verdict cells, coloured by closeness
  EXPECT_GT(count(html, "class=\"heat"), 20);
  EXPECT_THAT(html, HasSubstr("Where the columns&#39; arithmetic differs"));
  EXPECT_THAT(html, HasSubstr("Frame/none/r0.50/640x360"));
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(<td>[0-9.]+ ms \[[0-9.]+, [0-9.]+\]; x[0-9.]+</td>)")))
      << "a frame time with its interval and its ratio to the first column";
  EXPECT_THAT(html, HasSubstr("its images in its own folder"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(html, m, std::regex(R"(([0-9]+) of ([0-9]+) equivalence rows)")));
  std::cout << "llvmpipe against zink: " << m[0] << " differ in their largest ULP\n";
}

TEST_F(FleetReport, ThreeFoldersGiveTheFleetPageWithFramesAndTheirDifferences) {
  const auto r = runPbrcheck("report " + path("llvmpipe") + " " + path("zink") + " " +
                             path("llvmpipe") + " -o " + path("folders"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string html = slurp(dir_ / "folders" / "index.html");
  EXPECT_THAT(html, HasSubstr("Fleet: 3 GPUs and drivers"));
  EXPECT_TRUE(fs::exists(dir_ / "folders" / "images" / "fleet_frame_0.png"));
  EXPECT_TRUE(fs::exists(dir_ / "folders" / "images" / "fleet_frame_1_difference.png"));
  EXPECT_TRUE(fs::exists(dir_ / "folders" / "images" / "fleet_frame_2_error.png"));
  EXPECT_THAT(html, Not(HasSubstr("its images in its own folder")));
}

TEST_F(FleetReport, SelectPicksRunsAndABadSelectionIsRefused) {
  auto r = runPbrcheck("report --store " + url() + " --select 'gpu~zink' -o " + path("zink_only"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(slurp(dir_ / "zink_only" / "index.html"), HasSubstr("Fleet: 1 GPUs and drivers"));
  for (const std::string& bad :
       {std::string("--select 'colour=red'"), std::string("--select 'gpu~('"),
        std::string("--select 'tool'"), std::string("--select 'run_id=none'")}) {
    r = runPbrcheck("report --store " + url() + " " + bad + " -o " + path("bad"));
    EXPECT_EQ(r.exit_code, 2) << bad << r.out;
    EXPECT_THAT(r.err, HasSubstr("--select")) << bad;
    EXPECT_FALSE(fs::exists(path("bad"))) << bad;
  }
  r = runPbrcheck("report " + path("zink") + " --store " + url() + " --select gpu~zink -o " +
                  path("bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("not both"));
}

}  // namespace
}  // namespace pbrcheck
