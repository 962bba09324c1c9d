// `pbrcheck report --store sqlite:PATH`: the History section shows one trend plot per series of
// the store, with its interval as a band and each change point (bench/change_points.h) marked by a
// vertical line labelled with its step and p-value; a step injected into a stored series is marked
// where it is and a flat series has no mark; the store alone makes a page of the history; a bad
// store exits 2 naming it, and writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <string>

#include "store/results_store.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using test::slurp;

constexpr const char* kStep = "Frame/all/r0.50/640x360";
constexpr const char* kFlat = "Frame/none/r0.50/640x360";

std::string q(const fs::path& p) {  // (appends: GCC 12's -Wrestrict false positive on "'" + s)
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

// 30 runs of two benchmarks, each point with 2.5% noise (the median of 25 frames of 10%, as
// tests/change_points_test): kStep 20% slower from run 16 (commit c15) on, kFlat flat.
class ReportHistory : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("pbrcheck_report_history_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    auto store = store::ResultsStore::open(url());
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.025);
    for (int i = 0; i < 30; ++i) {
      char date[32], run[16], commit[16];
      std::snprintf(date, sizeof date, "2026-01-%02dT12:00:00Z", i + 1);
      std::snprintf(run, sizeof run, "run%d", 100 + i);
      std::snprintf(commit, sizeof commit, "c%d", i);
      const auto rec = [&](const std::string& name, double level) {
        const double ms = level * (1.0 + noise(rng));
        return store::BenchRecord{run,   name, commit,    date,      "llvmpipe", "Mesa",
                                  "cpu", ms,   0.97 * ms, 1.03 * ms, 25,         "{}"};
      };
      store.writeBench(run, "pbrcheck bench", "", true,
                       {rec(kStep, i >= 15 ? 12.0 : 10.0), rec(kFlat, 8.0)});
    }
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string url() { return "sqlite:" + (root_ / "history.db").string(); }
  static fs::path root_;
};
fs::path ReportHistory::root_;

// The plot descriptions the report drew (plots/plots.json), by title.
std::map<std::string, nlohmann::json> plotsByTitle(const fs::path& report) {
  std::map<std::string, nlohmann::json> out;
  const auto plots = nlohmann::json::parse(slurp(report / "plots" / "plots.json"));
  for (const auto& p : plots["plots"]) out[p["title"].get<std::string>()] = p;
  return out;
}

TEST_F(ReportHistory, TheStoreAloneGivesAPageOfTheHistoryWithAPlotPerSeries) {
  const fs::path out = root_ / "alone";
  const auto r = runPbrcheck("report --store " + q(url()) + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // The store's bench runs, of one GPU and driver: one column of frame cost, then the series.
  EXPECT_NE(r.out.find("over 1 columns; 2 series of "), std::string::npos) << r.out;
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("<section id=\"history\">"), std::string::npos);
  EXPECT_EQ(html.find("<section id=\"summary\""), std::string::npos) << "no result set, no summary";
  for (const char* name : {kStep, kFlat})
    EXPECT_NE(html.find(std::string("<h3>") + name + "</h3>"), std::string::npos) << name;
  const auto plots = plotsByTitle(out);
  ASSERT_EQ(plots.size(), 2u);
  for (const auto& [title, p] : plots) {
    const fs::path svg = out / p["file"].get<std::string>();
    EXPECT_NE(html.find("src=\"" + p["file"].get<std::string>() + "\""), std::string::npos);
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos) << svg;
    // The estimates against the run, and the interval as a band around them.
    EXPECT_EQ(p["series"][0]["y"].size(), 30u) << title;
    ASSERT_EQ(p["bands"].size(), 1u) << title;
    EXPECT_EQ(p["bands"][0]["low"].size(), 30u) << title;
    EXPECT_LT(p["bands"][0]["low"][0].get<double>(), p["series"][0]["y"][0].get<double>());
    EXPECT_GT(p["bands"][0]["high"][0].get<double>(), p["series"][0]["y"][0].get<double>());
    // The run axis labelled by commit and date, the last run among them.
    EXPECT_EQ(p["xticks"]["labels"].back(), "c29\n2026-01-30") << title;
  }
}

TEST_F(ReportHistory, TheInjectedStepIsMarkedWithItsStepAndPValueAndTheFlatSeriesIsNot) {
  const fs::path out = root_ / "marks";
  ASSERT_EQ(runPbrcheck("report --store " + q(url()) + " -o " + q(out)).exit_code, 0);
  const auto plots = plotsByTitle(out);
  ASSERT_EQ(plots.count(kStep), 1u);
  const auto& marks = plots.at(kStep)["vlines"];
  ASSERT_EQ(marks.size(), 1u) << marks.dump();
  EXPECT_EQ(marks[0]["x"].get<double>(), 15.5) << "between run 15 and run 16";
  std::smatch m;
  const std::string label = marks[0]["label"];
  ASSERT_TRUE(std::regex_match(label, m, std::regex(R"(\+([0-9.]+)%, p ([0-9.e+-]+))"))) << label;
  EXPECT_NEAR(std::stod(m[1]), 20.0, 3.0) << label;
  EXPECT_LT(std::stod(m[2]), 0.01) << label;
  EXPECT_TRUE(plots.at(kFlat)["vlines"].empty()) << plots.at(kFlat)["vlines"].dump();
  // The label is drawn (SVG text stays text), and the table under the plot lists the change.
  EXPECT_NE(slurp(out / plots.at(kStep)["file"].get<std::string>()).find(label), std::string::npos);
  const std::string html = slurp(out / "index.html");
  EXPECT_NE(html.find("run 16, c15 (2026-01-16T12:00:00Z): " + label), std::string::npos) << html;
  EXPECT_NE(html.find("<td>30</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>none</td>"), std::string::npos) << "the flat series' changes";
}

TEST_F(ReportHistory, TheFilterSelectsTheSeriesShown) {
  const fs::path out = root_ / "filtered";
  const auto r = runPbrcheck("report --store " + q(url()) + " --filter none -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto plots = plotsByTitle(out);
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_EQ(plots.begin()->first, kFlat);
  EXPECT_NE(slurp(out / "index.html").find("matching --filter none"), std::string::npos);
}

TEST_F(ReportHistory, WithAResultSetTheHistoryComesBeforeHowToReproduce) {
  const fs::path out = root_ / "both";
  const fs::path bench =
      fs::path(PBRCHECK_SOURCE_DIR) / "tests/data/bench/tiny_benchmark_1.7.1.json";
  const auto r = runPbrcheck("report " + q(bench) + " --store " + q(url()) + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(" checks, 0 failing; 2 series of "), std::string::npos) << r.out;
  const std::string html = slurp(out / "index.html");
  const auto summary = html.find("<section id=\"summary\""), history = html.find("id=\"history\""),
             reproduce = html.find("id=\"reproduce\"");
  ASSERT_NE(history, std::string::npos);
  EXPECT_LT(summary, history);
  EXPECT_LT(history, reproduce);
}

struct BadStore {
  const char* name;
  const char* args;  // ROOT stands for the suite's folder
  const char* expected;
};

class ReportBadStore : public ReportHistory, public ::testing::WithParamInterface<BadStore> {};

TEST_P(ReportBadStore, ExitsTwoNamingTheStoreAndWritesNothing) {
  std::ofstream(root_ / "not_sqlite.db") << "hello, not a database\n";
  std::string args = GetParam().args;
  for (size_t at = args.find("ROOT"); at != std::string::npos; at = args.find("ROOT"))
    args.replace(at, 4, root_.string());
  const auto r = runPbrcheck("report " + args + " -o " + q(root_ / "bad_out"));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "bad_out")) << "no report for a bad store";
  EXPECT_FALSE(fs::exists(root_ / "missing.db")) << "a missing store is not created";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ReportBadStore,
    ::testing::Values(
        BadStore{"not_sqlite", "--store sqlite:ROOT/not_sqlite.db", "not_sqlite.db"},
        BadStore{"missing", "--store sqlite:ROOT/missing.db", "missing.db: no such file"},
        BadStore{"postgresql", "--store postgresql://host/db", "postgresql://host/db"},
        BadStore{"bad_filter", "--store sqlite:ROOT/history.db --filter '('",
                 "not a regular expression"},
        BadStore{"filter_without_store", "tests --filter none", "--filter"},
        BadStore{"nothing_to_report", "", "or --store"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace pbrcheck
