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

namespace pbrcheck {
namespace {

// A Google Benchmark JSON baseline of one benchmark, `name`, baked at `bake_size`.
std::string writeBaseline(const std::filesystem::path& file, const std::string& name,
                          int bake_size) {
  nlohmann::json doc = {{"context", {{"bake_size", std::to_string(bake_size)}}},
                        {"benchmarks", nlohmann::json::array()}};
  for (int k = 0; k < 3; ++k)
    doc["benchmarks"].push_back({{"name", name},
                                 {"run_name", name},
                                 {"run_type", "iteration"},
                                 {"repetitions", 3},
                                 {"repetition_index", k},
                                 {"iterations", 1},
                                 {"real_time", 10.0 + k},
                                 {"cpu_time", 10.0 + k},
                                 {"time_unit", "ms"}});
  std::ofstream(file) << doc.dump(1);
  return file.string();
}

class BenchBaseline : public test::TempDirTest {};

// A baseline that shares no benchmark with the run compares nothing: exit 2, not "0 compared".
TEST_F(BenchBaseline, ABaselineWithNoBenchmarkInCommonIsAnError) {
  const std::string base = writeBaseline(dir_ / "base.json", "Frame/none/r0.50/1920x1080", 32);
  const auto r = test::runPbrcheck(
      "bench --filter Frame/none/r0.50/640x360 --repetitions 1 --min-time 0 --no-lab "
      "--bake-size 32 --baseline " +
      base);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("base.json: no benchmark in common"), std::string::npos) << r.err;
}

// A baseline baked at another size is refused before the run, naming both sizes.
TEST_F(BenchBaseline, ABaselineAtAnotherBakeSizeIsRefusedNamingBoth) {
  const std::string base = writeBaseline(dir_ / "base.json", "Frame/none/r0.50/640x360", 64);
  const auto r = test::runPbrcheck(
      "bench --filter Frame/none/r0.50/640x360 --repetitions 1 --min-time 0 --no-lab "
      "--bake-size 32 --baseline " +
      base);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--bake-size 64, this run with --bake-size 32"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("Frame/"), std::string::npos) << "refused before the run: " << r.out;
}

// bench's temporary run file is gone after a watchdog stop, SIGINT and SIGTERM.
TEST_F(BenchBaseline, TheTemporaryRunFileIsRemovedOnEveryWayOut) {
  std::filesystem::create_directories(dir_ / "tmp");
  const std::string tmp = "TMPDIR=" + path("tmp");
  const std::string run =
      "bench --filter Frame/all/r0.50/640x360 --repetitions 50 --min-time 0.2 --no-lab "
      "--bake-size 32";
  // A frame of 60000 sines a pixel: the watchdog stops the benchmark in its first frames.
  std::ofstream(dir_ / "slow.glsl") << test::slowedPixelColor(60000);
  const auto watchdog = test::runPbrcheck(
      run + " --shader-timeout 3 --shader ibl/pixel_color.glsl=" + path("slow.glsl"), tmp);
  EXPECT_EQ(watchdog.exit_code, 2) << watchdog.err;
  EXPECT_NE(watchdog.err.find("did not finish within 3 s"), std::string::npos) << watchdog.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "tmp")) << "after the watchdog's stop";
  for (const char* sig : {"INT", "TERM"}) {
    // Started in the background, signalled once its temporary file exists.
    const std::string line = "sh -c '" + tmp + " " + std::string(PBRCHECK_BINARY) + " " + run +
                             " >/dev/null 2>&1 & p=$!; for i in $(seq 600); do "
                             "ls " +
                             path("tmp") +
                             "/pbrcheck_bench_* >/dev/null 2>&1 && break; "
                             "sleep 0.05; done; sleep 0.5; kill -" +
                             sig + " $p; wait $p'";
    EXPECT_NE(std::system(line.c_str()), -1);
    EXPECT_TRUE(std::filesystem::is_empty(dir_ / "tmp")) << "after SIG" << sig;
  }
}

}  // namespace
}  // namespace pbrcheck
