// pbrcheck history (cli/history_command.h), through runHistory: each series is listed with its
// runs, last estimate and clock, a step injected into a stored series is reported with the commits
// either side of it, and a bad store or filter is an InputError. (The command line itself is
// tested once main.cpp wires the subcommand in.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "cli/history_command.h"
#include "io/error.h"
#include "store/results_store.h"

namespace pbrcheck::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// 40 runs of one benchmark, each the median of 25 frames of 10% noise (as tests/change_points),
// 5% slower from run 21 (commit c20) on; and 40 flat runs of another.
std::string storeWithAStep() {
  const fs::path dir =
      fs::temp_directory_path() / ("pbrcheck_history_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string url = "sqlite:" + (dir / "h.db").string();
  auto store = store::ResultsStore::open(url);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.1);
  const auto point = [&](double level) {
    std::vector<double> frames(25);
    for (double& f : frames) f = level * (1.0 + noise(rng));
    std::nth_element(frames.begin(), frames.begin() + 12, frames.end());
    return frames[12];
  };
  for (int i = 0; i < 40; ++i) {
    char date[32];
    std::snprintf(date, sizeof date, "2026-01-%02dT12:00:00Z", i / 2 + 1);
    char run[16], commit[16];  // (snprintf: GCC 12's -Wrestrict false positive on "c" + string)
    std::snprintf(run, sizeof run, "run%d", 100 + i);
    std::snprintf(commit, sizeof commit, "c%d", i);
    const auto rec = [&](const std::string& name, double ms) {
      return store::BenchRecord{run,   name, commit,    date,      "llvmpipe", "Mesa",
                                "cpu", ms,   0.97 * ms, 1.03 * ms, 25,         "{}"};
    };
    store.writeBench(run, "pbrcheck bench", "", true,
                     {rec("Frame/all/r0.50/640x360", point(i >= 20 ? 10.5 : 10.0)),
                      rec("Frame/none/r0.50/640x360", point(8.0))});
  }
  return url;
}

TEST(HistoryCommand, ListsEachSeriesAndTheInjectedStepWithItsCommits) {
  const HistoryOptions o{.store = storeWithAStep()};
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(runHistory(o), kExitPass);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_THAT(out, HasSubstr("Frame/all/r0.50/640x360: 40 runs, last "));
  EXPECT_THAT(out, HasSubstr("Frame/none/r0.50/640x360: 40 runs"));
  EXPECT_THAT(out, HasSubstr("(cpu, 2026-01-20T12:00:00Z)"));
  EXPECT_THAT(out, HasSubstr("change at run 21: c19 (2026-01-10T12:00:00Z) -> c20 "
                             "(2026-01-11T12:00:00Z): +"));
  // One change in all: none in the flat series.
  EXPECT_EQ(out.find("change at"), out.rfind("change at")) << out;
}

TEST(HistoryCommand, TheFilterSelectsSeries) {
  const HistoryOptions o{.store = storeWithAStep(), .filter = "none"};
  ::testing::internal::CaptureStdout();
  runHistory(o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_THAT(out, HasSubstr("Frame/none/"));
  EXPECT_THAT(out, Not(HasSubstr("Frame/all/")));
}

TEST(HistoryCommand, ABadStoreOrFilterIsAnInputError) {
  EXPECT_THROW(runHistory({.store = "postgresql://host/db"}), InputError);
  EXPECT_THROW(runHistory({.store = "sqlite:/no/such/folder/h.db"}), InputError);
  EXPECT_THROW(runHistory({.store = storeWithAStep(), .filter = "(unclosed"}), InputError);
}

}  // namespace
}  // namespace pbrcheck::cli
