// `pbrcheck history` over a series stored by real runs (issue 12, "Done when"): ten `bench
// --store` runs of one case, the last five with a shader slowed several times over (commits c6 to
// c10), and `history` finds the step between c5 and c6; a bad store exits 2 naming it.
#include <gtest/gtest.h>

#include <fstream>

#include "support/fixtures.h"
#include "support/run_command.h"
#include "support/slowed_shader.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

class HistoryCli : public test::TempDirTest {
 protected:
  std::string slowedShader() const {
    std::ofstream(dir_ / "slow.glsl") << test::slowedPixelColor(500);
    return path("slow.glsl");
  }
};

TEST_F(HistoryCli, FindsTheStepInASeriesStoredByRealRuns) {
  const std::string store = "sqlite:" + path("history.db");
  const std::string slow = slowedShader();
  for (int run = 1; run <= 10; ++run) {
    const auto r = runPbrcheck(
        "bench --filter 'Frame/all/r0.50/640x360' --repetitions 4 --min-time 0.02 --no-lab "
        "--bake-size 32 --store " +
        store + " --commit c" + std::to_string(run) +
        (run > 5 ? " --shader ibl/pixel_color.glsl=" + slow : std::string()));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    ASSERT_NE(r.out.find("Stored as run "), std::string::npos) << r.out;
  }
  const auto h = runPbrcheck("history --store " + store + " --filter '^Frame/all/'");
  ASSERT_EQ(h.exit_code, 0) << h.out << h.err;
  EXPECT_NE(h.out.find("Frame/all/r0.50/640x360: 10 runs"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("change at run 6: c5"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("-> c6"), std::string::npos) << h.out;
  std::cout << h.out;

  const auto bad = runPbrcheck("history --store postgresql://nowhere/db");
  EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("postgresql://nowhere/db"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace pbrcheck
