// `pbrcheck report`: the report of one result set has every section, every image it shows exists
// and every plot is drawn; two result sets are compared with the changed verdicts first; text is
// HTML-escaped; the same results give the same report; a previous report is replaced, anything
// else is not; bad input exits 2 naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using test::slurp;

std::string q(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

// Two result sets, made once: A, the shipped shaders (validate with IBL and the frame, a render
// with --check, a short bench); B, a BRDF with a bug (its BRDF checks fail), its own bench. B's
// folder name holds characters that HTML must escape.
class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("pbrcheck_report_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "A");
    fs::create_directories(b());
    const std::string bench =
        " --filter 'Frame/(none|all)/r0.50/640x360' --repetitions 4 --min-time 0.02 --no-lab "
        "--bake-size 32";
    ASSERT_EQ(runPbrcheck("validate --quiet --out " + q(root_ / "A")).exit_code, 0);
    ASSERT_EQ(
        runPbrcheck("render --width 96 --height 54 --check --quiet -o " + q(root_ / "A" / "render"))
            .exit_code,
        0);
    ASSERT_EQ(runPbrcheck("bench" + bench + " --out " + q(root_ / "A" / "bench.json")).exit_code,
              0);
    // The bug: F_Schlick's exponent 4 instead of 5.
    std::string brdf = slurp(fs::path(PBRCHECK_SOURCE_DIR) / "brdf/brdf.glsl");
    const std::string five = "pow(1.0 - LoH, 5.0)";
    const auto at = brdf.find(five);
    ASSERT_NE(at, std::string::npos) << "brdf/brdf.glsl changed: update the test's bug";
    brdf.replace(at, five.size(), "pow(1.0 - LoH, 4.0)");
    std::ofstream(root_ / "buggy_brdf.glsl") << brdf;
    const auto r = runPbrcheck("validate --quiet --no-ibl --brdf " + q(root_ / "buggy_brdf.glsl") +
                               " --out " + q(b()));
    ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
    ASSERT_EQ(runPbrcheck("bench" + bench + " --out " + q(b() / "bench.json")).exit_code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path b() { return root_ / "B <b>&\"x\""; }
  static fs::path root_;
};
fs::path Report::root_;

std::vector<std::string> attributeValues(const std::string& html, const std::string& attribute) {
  std::vector<std::string> out;
  const std::regex re(attribute + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST_F(Report, OneResultSetHasEverySectionAndEveryImage) {
  const fs::path out = root_ / "report_a";
  const auto r = runPbrcheck("report " + q(root_ / "A") + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find((out / "index.html").string()), std::string::npos) << r.out;
  const std::string html = slurp(out / "index.html");
  for (const char* id : {"summary", "equivalence", "ibl", "frames", "bench", "reproduce"})
    EXPECT_NE(html.find(std::string("<section id=\"") + id + "\""), std::string::npos) << id;
  // The summary first, with the GPU strings, the commit and the command that made the results.
  EXPECT_LT(html.find("id=\"summary\""), html.find("id=\"equivalence\""));
  EXPECT_NE(html.find("llvmpipe"), std::string::npos);
  EXPECT_NE(html.find("pbrcheck validate --quiet --out"), std::string::npos);
  EXPECT_NE(html.find("Every one of the"), std::string::npos);
  // What the issue asks to see: the oracles, the furnace, the split sum, the swipe, the cost chart.
  for (const char* text :
       {"max A + B", "The energy a white metal reflects", "The split-sum approximation",
        "type=\"range\"", "frame time over the time without maps", "Rendered frame",
        "render --check"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  // Every image and plot it shows is in the folder: PNGs by OpenImageIO, SVGs by matplotlib.
  const auto sources = attributeValues(html, "src");
  EXPECT_GE(sources.size(), 20u);
  int svgs = 0;
  for (const auto& s : sources) {
    ASSERT_TRUE(fs::is_regular_file(out / s)) << s;
    EXPECT_GT(fs::file_size(out / s), 100u) << s;
    if (fs::path(s).extension() == ".svg") {
      ++svgs;
      EXPECT_NE(slurp(out / s).find("<svg"), std::string::npos) << s;
    }
  }
  EXPECT_GE(svgs, 6);  // two error profiles, split sums, the furnace, two cost charts
  // Nothing but the report in the parent folder: no temporary folder left.
  for (const auto& e : fs::directory_iterator(root_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(Report, TwoResultSetsListTheChangedVerdictsFirst) {
  const fs::path out = root_ / "report_ab";
  const auto r = runPbrcheck("report " + q(root_ / "A") + " " + q(b()) + " -o " + q(out));
  EXPECT_EQ(r.exit_code, 1) << "B's checks fail: " << r.out << r.err;
  EXPECT_NE(r.out.find("verdicts changed from A to B"), std::string::npos) << r.out;
  const std::string html = slurp(out / "index.html");
  const auto changed = html.find("Verdicts that changed from A to B");
  const auto every = html.find("Every check run in both, side by side");
  ASSERT_NE(changed, std::string::npos);
  ASSERT_NE(every, std::string::npos);
  EXPECT_LT(changed, every);
  // F (the bug's term) is among the changed ones: pass in A, FAIL in B.
  const std::string changed_table = html.substr(changed, every - changed);
  EXPECT_NE(changed_table.find("<td>F_Schlick</td><td class=\"pass\">pass</td>"), std::string::npos)
      << changed_table.substr(0, 2000);
  EXPECT_NE(changed_table.find("FAIL"), std::string::npos);
  // B ran no IBL and no frame: those checks are of one run only, not changed verdicts.
  EXPECT_EQ(changed_table.find("Image-based lighting"), std::string::npos);
  EXPECT_NE(html.find("Checks of one run only"), std::string::npos);
  // The timings side by side with their ratios; no regression verdict (that is bench's).
  EXPECT_NE(html.find("B against A"), std::string::npos);
  EXPECT_NE(html.find("Frame/all/r0.50/640x360"), std::string::npos);
  EXPECT_NE(html.find("class=\"deltas\""), std::string::npos);
  EXPECT_EQ(html.find("REGRESSION"), std::string::npos);
}

// A mapped shader with declared approximations: the report shows the model its rows were checked
// against, the robustness row's meaning, and the approximations as accuracy measurements beside
// the equivalence rows (the verdicts are the result's own).
class MappedReport : public test::TempDirTest {};

TEST_F(MappedReport, ShowsTheModelTheRobustnessRowAndTheApproximations) {
  const fs::path results = path("results"), out = path("report");
  const std::string map =
      std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/brdf/gallery/threejs_physical_approx.json";
  auto r = runPbrcheck("validate --quiet --no-ibl --count 20000 --brdf-map " + map + " --out " +
                       q(results));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = runPbrcheck("report " + q(results) + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string html = slurp(out / "index.html");
  for (const char* text :
       {"Reference model:", "geometry smith-ggx-height-correlated", "approximations declared: F V",
        "robustness: NaN or Inf values", "BRDF: approximations declared in the mapping",
        "F_Schlick: max |error| against the model",
        "V_Smith: max relative error against the model"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
}

TEST_F(Report, TextIsHtmlEscaped) {
  const fs::path out = root_ / "report_escaped";
  runPbrcheck("report " + q(root_ / "A") + " " + q(b()) + " -o " + q(out));
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("B &lt;b&gt;&amp;&quot;x&quot;"), std::string::npos);
  EXPECT_EQ(html.find("B <b>&\"x\""), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
}

TEST_F(Report, SameResultsGiveTheSameReport) {
  const fs::path one = root_ / "same_1", two = root_ / "same_2";
  ASSERT_EQ(runPbrcheck("report " + q(root_ / "A") + " -o " + q(one)).exit_code, 0);
  ASSERT_EQ(runPbrcheck("report " + q(root_ / "A") + " -o " + q(two)).exit_code, 0);
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(one))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), one).string());
  EXPECT_GT(files.size(), 20u);
  for (const auto& f : files) EXPECT_EQ(slurp(one / f), slurp(two / f)) << f;
}

TEST_F(Report, ReplacesAPreviousReportAndNothingElse) {
  const fs::path out = root_ / "replaced";
  ASSERT_EQ(runPbrcheck("report " + q(root_ / "A") + " -o " + q(out)).exit_code, 0);
  std::ofstream(out / "stale.txt") << "from an earlier report";
  ASSERT_EQ(runPbrcheck("report " + q(root_ / "A") + " -o " + q(out)).exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "stale.txt")) << "the previous report is replaced whole";
  EXPECT_TRUE(fs::exists(out / "index.html"));

  const fs::path mine = root_ / "not_a_report";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "mine";
  const auto r = runPbrcheck("report " + q(root_ / "A") + " -o " + q(mine));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("was not written by pbrcheck"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(mine / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(mine / "index.html"));
}

struct BadInput {
  const char* name;
  const char* args;  // ROOT stands for the suite's folder
  const char* expected;
};

class ReportBadInput : public Report, public ::testing::WithParamInterface<BadInput> {};

TEST_P(ReportBadInput, ExitsTwoNamingTheProblem) {
  const fs::path bad = root_ / "bad";
  fs::create_directories(bad / "empty");
  fs::create_directories(bad / "corrupt");
  std::ofstream(bad / "corrupt" / "validate.json") << "{\"tool\": \"pbrcheck validate\", ";
  std::ofstream(bad / "other.json") << "{\"hello\": 1}";
  std::string args = GetParam().args;
  for (size_t at = args.find("ROOT"); at != std::string::npos; at = args.find("ROOT"))
    args.replace(at, 4, root_.string());
  const auto r = runPbrcheck("report " + args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "bad" / "out")) << "no report for bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ReportBadInput,
    ::testing::Values(
        BadInput{"missing", "ROOT/bad/nothing -o ROOT/bad/out", "bad/nothing: no such file"},
        BadInput{"no_results", "ROOT/bad/empty -o ROOT/bad/out", "holds no pbrcheck result"},
        BadInput{"corrupt_json", "ROOT/bad/corrupt -o ROOT/bad/out",
                 "corrupt/validate.json: not JSON"},
        BadInput{"not_a_result", "ROOT/bad/other.json -o ROOT/bad/out", "not a pbrcheck result"},
        BadInput{"select_with_sets",
                 "ROOT/A --store sqlite:ROOT/none.db --select gpu~x -o ROOT/bad/out", "not both"},
        BadInput{"out_in_missing_folder", "ROOT/A -o ROOT/bad/nowhere/out", "does not exist"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace pbrcheck
