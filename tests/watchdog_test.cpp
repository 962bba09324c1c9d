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

}  // namespace
}  // namespace pbrcheck
