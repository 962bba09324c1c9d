// `pbrcheck bench` as CI runs it: the matrix's names, its Google Benchmark JSON (every repetition,
// the context with LP_NUM_THREADS), and the regression rule against a baseline: the unchanged
// shader passes, a deliberately slowed one (an extra loop in getPixelColor) is flagged with exit
// 1; bad input exits 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

// One small benchmark, quick to repeat: every map at 640 x 360, a small bake.
const std::string kOne =
    " --filter 'Frame/all/r0.50/640x360' --repetitions 6 --min-time 0.05 --no-lab --bake-size 32"
    " --no-color";

class BenchCli : public test::TempDirTest {
 protected:
  // ibl/pixel_color.glsl with a loop of `iterations` transcendental steps per pixel, whose result
  // is kept (scaled to nothing) so that the compiler cannot drop it.
  std::string slowedShader(int iterations) const {
    std::string text = test::slurp(fs::path(PBRCHECK_SOURCE_DIR) / "ibl/pixel_color.glsl");
    const std::string at = "  c.color = combineLighting(c.direct, c.ibl, mat);";
    EXPECT_NE(text.find(at), std::string::npos);
    text.replace(text.find(at), at.size(),
                 at + "\n  vec3 slow = P;\n  for (int i = 0; i < " + std::to_string(iterations) +
                     "; ++i) slow = sin(slow * 1.7 + vec3(float(i)));\n"
                     "  c.color.rgb += slow * 1e-20;");
    std::ofstream(dir_ / "slow_pixel_color.glsl") << text;
    return path("slow_pixel_color.glsl");
  }
};

// The matrix: 5 roughness x 10 map cases x 3 resolutions, the tessellation sweep, the lab.
TEST_F(BenchCli, ListsTheWholeMatrix) {
  const auto r = runPbrcheck("bench --list --no-lab");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  size_t frames = 0;
  for (size_t at = r.out.find("Frame/"); at != std::string::npos; at = r.out.find("Frame/", at + 1))
    ++frames;
  EXPECT_EQ(frames, 150u + 4u);
  for (const char* name : {"Frame/none/r0.00/640x360", "Frame/displacement/r1.00/1920x1080",
                           "Frame/all/r0.50/1280x720", "Frame/tessellation/1024/1280x720"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

// The run's file is Google Benchmark's JSON with every repetition and the run's context; the
// unchanged shader against it is no regression; the slowed shader is one, with exit 1.
TEST_F(BenchCli, SlowedShaderIsARegressionAndTheUnchangedOneIsNot) {
  const auto base = runPbrcheck("bench" + kOne + " --out " + path("base.json"));
  ASSERT_EQ(base.exit_code, 0) << base.out << base.err;
  const auto j = nlohmann::json::parse(test::slurp(path("base.json")));
  int repetitions = 0;
  for (const auto& b : j["benchmarks"])
    if (b["run_type"] == "iteration") {
      ++repetitions;
      EXPECT_GT(b["real_time"].get<double>(), 0.0);
      EXPECT_TRUE(b.contains("mpix_per_s") && b.contains("fps") && b.contains("gl_timer_ms"));
    }
  EXPECT_EQ(repetitions, 6);
  EXPECT_TRUE(j["context"].contains("LP_NUM_THREADS"));
  EXPECT_TRUE(j["context"].contains("gl_renderer"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
      << "base.json and no temporary file";

  // A machine's noise stays well inside a 50% minimum change; the slowed shader (several times
  // the frame's cost: on CI's machines 100 iterations added only +49%) does not.
  const auto same =
      runPbrcheck("bench" + kOne + " --min-change 0.5 --baseline " + path("base.json"));
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("no regression"), std::string::npos) << same.out;

  const auto slow =
      runPbrcheck("bench" + kOne + " --min-change 0.5 --baseline " + path("base.json") +
                  " --shader ibl/pixel_color.glsl=" + slowedShader(500));
  EXPECT_EQ(slow.exit_code, 1) << slow.out << slow.err;
  EXPECT_NE(slow.out.find("REGRESSION"), std::string::npos) << slow.out;
  std::cout << slow.out.substr(slow.out.find("Against the baseline")) << "\n";
}

struct BadInput {
  const char* name;
  const char* args;
  const char* expected;
};

class BenchBadInput : public test::TempDirTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(BenchBadInput, ExitsTwoNamingTheProblem) {
  std::ofstream(dir_ / "not_benchmark.json") << R"({"benchmarks": [{"name": 3}]})";
  std::string args = GetParam().args;
  for (size_t at = args.find("DIR"); at != std::string::npos; at = args.find("DIR"))
    args.replace(at, 3, dir_.string());
  const auto r = runPbrcheck("bench --no-lab " + args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BenchBadInput,
    ::testing::Values(BadInput{"missing_baseline", "--baseline DIR/none.json", "none.json"},
                      BadInput{"baseline_not_benchmark_json", "--baseline DIR/not_benchmark.json",
                               "not_benchmark.json"},
                      BadInput{"bad_filter", "--filter 'Frame/(all'", "--filter"},
                      BadInput{"filter_matches_nothing", "--filter NoSuchBenchmark",
                               "no benchmark matches"},
                      BadInput{"out_in_missing_folder", "--out DIR/nowhere/run.json", "nowhere"},
                      BadInput{"shader_not_of_the_project", "--shader brdf/nothing.glsl=DIR/x.glsl",
                               "brdf/nothing.glsl"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace pbrcheck
