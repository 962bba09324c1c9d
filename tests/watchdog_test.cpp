// The watchdog (gpu/watchdog.h): a shader that runs for minutes is stopped after the stated time
// limit with exit code 2 and one line that names the shader and the limit; nothing is written;
// the shipped shaders, far below the limit, are never stopped.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

class Watchdog : public test::TempDirTest {
 protected:
  // brdf/brdf.glsl with D_GGX running ten loops of 60000 dependent sines per invocation
  // (llvmpipe ends any single loop after 65535 iterations, so one endless loop would not do):
  // 6 * 10^5 sines per configuration, hours for a batch of 2^18.
  std::string slowBrdf() const {
    std::string text = test::slurp(fs::path(PBRCHECK_SOURCE_DIR) / "brdf/brdf.glsl");
    const std::string at = "  return a2 / (PI * d * d);\n}";
    EXPECT_NE(text.find(at), std::string::npos) << "brdf/brdf.glsl changed: update the test";
    std::string loops = "  float slow = NoH;\n";
    for (int k = 0; k < 10; ++k)
      loops += "  for (int i = 0; i < 60000; ++i) slow = sin(slow * 1.3 + float(i));\n";
    text.replace(text.find(at), at.size(), loops + "  return a2 / (PI * d * d) + slow * 1e-30;\n}");
    std::ofstream(dir_ / "slow_brdf.glsl") << text;
    return path("slow_brdf.glsl");
  }
};

TEST_F(Watchdog, StopsAShaderThatRunsForMinutesAfterTheLimit) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = runPbrcheck("validate --no-ibl --count 1000000 --shader-timeout 3 --json " +
                             path("result.json") + " --brdf " + slowBrdf());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("slow_brdf.glsl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did not finish within 3 s"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 60.0) << "stopped near its limit, not after the shader's minutes";
  EXPECT_FALSE(fs::exists(path("result.json"))) << "nothing written";
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// The same limit from the environment.
TEST_F(Watchdog, TheLimitComesFromTheEnvironmentToo) {
  const auto r = runPbrcheck("validate --no-ibl --count 1000000 --brdf " + slowBrdf(),
                             "PBRCHECK_SHADER_TIMEOUT=2");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("did not finish within 2 s"), std::string::npos) << r.err;
}

// The shipped shaders under a tight limit: each wait for GPU work is far below a second.
TEST_F(Watchdog, NeverStopsTheShippedShaders) {
  const auto r = runPbrcheck("validate --quiet --shader-timeout 20");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto render = runPbrcheck("render --quiet --shader-timeout 20 -o " + path("frame"));
  EXPECT_EQ(render.exit_code, 0) << render.out << render.err;
}

// A limit too large for a deadline (1e10 s overflows steady_clock's nanoseconds), or infinite,
// is no limit: a healthy run is not stopped at once.
TEST_F(Watchdog, LargeAndInfiniteLimitsMeanNoLimit) {
  for (const std::string limit : {"1e10", "1e308", "inf"}) {
    const auto r =
        runPbrcheck("validate --no-ibl --no-frame --count 1000 --quiet --shader-timeout " + limit);
    EXPECT_EQ(r.exit_code, 0) << limit << ": " << r.err;
    EXPECT_EQ(r.err.find("did not finish"), std::string::npos) << limit << ": " << r.err;
  }
  const auto env = runPbrcheck("validate --no-ibl --no-frame --count 1000 --quiet",
                               "PBRCHECK_SHADER_TIMEOUT=inf");
  EXPECT_EQ(env.exit_code, 0) << env.err;
}

// NaN, a negative number and malformed values are errors that name the option or the variable,
// in one short line, before any work.
TEST_F(Watchdog, MalformedLimitsAreRefusedNamingTheOptionOrTheVariable) {
  for (const std::string limit : {"nan", "-1", "abc", "5s"}) {
    const auto r =
        runPbrcheck("validate --no-ibl --no-frame --count 1000 --shader-timeout " + limit);
    EXPECT_EQ(r.exit_code, 2) << limit << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("--shader-timeout"), std::string::npos) << limit << ": " << r.err;
    EXPECT_LT(r.err.size(), 300u) << limit << ": " << r.err;
    const auto env = runPbrcheck("validate --no-ibl --no-frame --count 1000",
                                 "PBRCHECK_SHADER_TIMEOUT=" + limit);
    EXPECT_EQ(env.exit_code, 2) << limit << ": " << env.out << env.err;
    EXPECT_NE(env.err.find("PBRCHECK_SHADER_TIMEOUT"), std::string::npos) << limit << env.err;
    EXPECT_EQ(env.out.find("BRDF"), std::string::npos) << "refused before any work: " << env.out;
  }
}

// A BRDF file whose D_GGX holds 2^`doublings` copies of a statement through macros that each
// use the one before twice: a few hundred bytes of source.
std::string macroBrdf(const fs::path& dir, int doublings, const std::string& name) {
  std::string text = test::slurp(fs::path(PBRCHECK_SOURCE_DIR) / "brdf/brdf.glsl");
  std::string defines = "#define S0 slow = sin(slow * 1.3);\n";
  for (int k = 1; k <= doublings; ++k)
    defines += "#define S" + std::to_string(k) + " S" + std::to_string(k - 1) + " S" +
               std::to_string(k - 1) + "\n";
  const std::string at = "  return a2 / (PI * d * d);\n}";
  text.replace(text.find(at), at.size(),
               "  float slow = NoH;\n  S" + std::to_string(doublings) +
                   "\n  return a2 / (PI * d * d) + slow * 1e-30;\n}");
  text.insert(text.find("float D_GGX("), defines);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

// The macro bomb of issue 13 (22 doublings: 40 s and 4 GB in Mesa's preprocessor) is refused at
// once, naming the file, the line and the macro.
TEST_F(Watchdog, AMacroBombIsRefusedBeforeTheCompilerExpandsIt) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r =
      runPbrcheck("validate --no-ibl --count 1000 --brdf " + macroBrdf(dir_, 22, "bomb.glsl"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("bomb.glsl:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the macro S22 expands to more than"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 30.0) << "refused, not expanded";
}

// Compiling is under the watchdog: a source below the expansion bound whose compile takes far
// longer than the limit (2^13 statements: seconds in llvmpipe's LLVM) is stopped with the
// watchdog's message.
TEST_F(Watchdog, CompilingIsUnderTheWatchdog) {
  const auto r = runPbrcheck("validate --no-ibl --count 1000 --shader-timeout 0.05 --brdf " +
                             macroBrdf(dir_, 13, "long_compile.glsl"));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("long_compile.glsl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(compiling the"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did not finish within 0.05 s"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pbrcheck
