// `pbrcheck bench` as CI runs it: the matrix's names, its Google Benchmark JSON (every repetition,
// the context with LP_NUM_THREADS), the comparison with a baseline, and --ab: the unchanged shader
// passes, a deliberately slowed one (an extra loop in getPixelColor) is flagged with exit 1, on a
// loaded machine too; bad input exits 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "support/fixtures.h"
#include "support/run_command.h"
#include "support/slowed_shader.h"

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
  std::string slowedShader(int iterations) const {
    std::ofstream(dir_ / "slow_pixel_color.glsl") << test::slowedPixelColor(iterations);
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

// The run's file is Google Benchmark's JSON with every repetition and the run's context. Against
// a stored baseline the run prints its table of deltas; its verdict is not asserted: a baseline
// from another time compares the machine as much as the shader (issue 12), which --ab answers.
TEST_F(BenchCli, WritesGoogleBenchmarkJsonAndComparesWithABaseline) {
  const auto base = runPbrcheck("bench" + kOne + " --out " + path("base.json"));
  ASSERT_EQ(base.exit_code, 0) << base.out << base.err;
  const auto j = nlohmann::json::parse(test::slurp(path("base.json")));
  int repetitions = 0;
  for (const auto& b : j["benchmarks"])
    if (b["run_type"] == "iteration" && b["name"].get<std::string>().rfind("Frame/", 0) == 0) {
      ++repetitions;
      EXPECT_GT(b["real_time"].get<double>(), 0.0);
      EXPECT_TRUE(b.contains("mpix_per_s") && b.contains("fps") && b.contains("gl_timer_ms"));
    }
  EXPECT_EQ(repetitions, 6);
  for (const auto& b : j["benchmarks"])  // the median's interval as two more aggregates
    if (b["name"] == "Frame/all/r0.50/640x360/manual_time_ci_low") ++repetitions;
  EXPECT_EQ(repetitions, 7) << "a _ci_low aggregate";
  EXPECT_TRUE(j["context"].contains("LP_NUM_THREADS"));
  EXPECT_TRUE(j["context"].contains("gl_renderer"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
      << "base.json and no temporary file";

  const auto again = runPbrcheck("bench" + kOne + " --baseline " + path("base.json"));
  EXPECT_TRUE(again.exit_code == 0 || again.exit_code == 1) << again.out << again.err;
  EXPECT_NE(again.out.find("Against the baseline"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("Frame/all/r0.50/640x360"), std::string::npos) << again.out;
}

// --ab times both shaders in this process, pair by pair, so that a loaded machine slows both
// sides of a pair alike: an unchanged copy is "no change" (exit 0) and a shader slowed several
// times over is a REGRESSION (exit 1), with a minimum change of 10% that no drift of the machine
// reaches in a ratio of paired frames. The comparison's JSON carries the ratio's interval.
TEST_F(BenchCli, AbFlagsASlowedShaderAndPassesAnUnchangedCopy) {
  const std::string shipped = (fs::path(PBRCHECK_SOURCE_DIR) / "brdf/brdf.glsl").string();
  fs::copy_file(shipped, dir_ / "copy.glsl");
  const std::string ab = " --bake-size 32 --min-change 0.1 --max-seconds 60 --ab ";

  const auto same =
      runPbrcheck("bench" + ab + shipped + " " + path("copy.glsl") + " --out " + path("same.json"));
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("bench --ab: no change"), std::string::npos) << same.out;
  const auto j = nlohmann::json::parse(test::slurp(path("same.json")));
  ASSERT_EQ(j["cases"].size(), 1u);
  const auto& c = j["cases"][0];
  EXPECT_EQ(c["name"], "Frame/all/r0.50/640x360");
  EXPECT_GE(c["pairs"].get<int>(), 6) << "the fewest pairs for a bounded interval";
  ASSERT_TRUE(c["ratio"]["low"].is_number() && c["ratio"]["high"].is_number()) << c["ratio"];
  EXPECT_LE(c["ratio"]["low"].get<double>(), 1.1);
  EXPECT_GE(c["ratio"]["high"].get<double>(), 0.9);
  EXPECT_EQ(j["a"]["kind"], "BRDF file");
  EXPECT_TRUE(j["clock"] == "cpu" || j["clock"] == "gl_timer") << j["clock"];

  // A shader folder laid out like the project's, its pixel_color.glsl slowed.
  fs::create_directories(dir_ / "slow/ibl");
  fs::copy_file(slowedShader(150), dir_ / "slow/ibl/pixel_color.glsl");
  const auto slow = runPbrcheck("bench" + ab + shipped + " " + path("slow"));
  EXPECT_EQ(slow.exit_code, 1) << slow.out << slow.err;
  EXPECT_NE(slow.out.find("REGRESSION"), std::string::npos) << slow.out;
  EXPECT_NE(slow.out.find("shader folder"), std::string::npos) << slow.out;
  std::cout << slow.out << "\n";
}

// A mapping file (the bring-your-own-shader form) is a side as well: against itself, no change.
TEST_F(BenchCli, AbTakesAMappingFile) {
  const std::string map =
      (fs::path(PBRCHECK_SOURCE_DIR) / "tests/data/brdf/gallery/filament_engine.json").string();
  const auto r =
      runPbrcheck("bench --bake-size 32 --min-change 0.1 --max-seconds 30 --ab " + map + " " + map);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("mapping file"), std::string::npos) << r.out;
}

struct BadInput {
  const char* name;
  const char* args;
  const char* expected;
};

class BenchBadInput : public test::TempDirTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(BenchBadInput, ExitsTwoNamingTheProblem) {
  std::ofstream(dir_ / "not_benchmark.json") << R"({"benchmarks": [{"name": 3}]})";
  std::ofstream(dir_ / "x.glsl") << "// a BRDF file\n";
  std::string args = GetParam().args;
  for (size_t at = args.find("DIR"); at != std::string::npos; at = args.find("DIR"))
    args.replace(at, 3, dir_.string());
  const auto r = runPbrcheck("bench --no-lab " + args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BenchBadInput,
    ::testing::Values(
        BadInput{"missing_baseline", "--baseline DIR/none.json", "none.json"},
        BadInput{"baseline_not_benchmark_json", "--baseline DIR/not_benchmark.json",
                 "not_benchmark.json"},
        BadInput{"bad_filter", "--filter 'Frame/(all'", "--filter"},
        BadInput{"filter_matches_nothing", "--filter NoSuchBenchmark", "no benchmark matches"},
        BadInput{"out_in_missing_folder", "--out DIR/nowhere/run.json", "nowhere"},
        BadInput{"shader_not_of_the_project", "--shader brdf/nothing.glsl=DIR/x.glsl",
                 "brdf/nothing.glsl"},
        BadInput{"ab_missing_side", "--ab DIR/none.glsl DIR/none.glsl", "none.glsl"},
        BadInput{"ab_folder_without_shaders", "--ab DIR DIR",
                 "holds files at the project's shader paths"},
        BadInput{"ab_bad_clock", "--ab DIR/x.glsl DIR/x.glsl --clock sundial", "--clock sundial"},
        BadInput{"ab_with_baseline", "--ab DIR/x.glsl DIR/x.glsl --baseline DIR/b.json",
                 "--baseline"},
        BadInput{"ab_filter_matches_nothing", "--ab DIR/x.glsl DIR/x.glsl --filter Nope",
                 "no case of the matrix"},
        BadInput{"ab_bad_mapping", "--ab DIR/not_benchmark.json DIR/x.glsl", "not_benchmark.json"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace pbrcheck
