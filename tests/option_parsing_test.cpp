// The option parsers over their whole input range, extremes included. A unit test, so that the
// sanitizer build (UBSan) runs them: `bake --levels 33` once passed validation through an
// undefined shift (issue 13, item 7).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gpu/watchdog.h"
#include "ibl/bake.h"
#include "io/error.h"

namespace pbrcheck {
namespace {

// Levels are valid from 1 to the size's own count of levels (size 256: 256 .. 1, nine), and
// every other count, up to the int's extremes, is refused with the range.
TEST(BakeParams, LevelsOutsideTheSizesPyramidAreRefusedForEverySize) {
  for (int size = 2; size <= 4096; size *= 2) {
    ibl::BakeParams p;
    p.size = size;
    p.irradiance_source_size = std::min(size, 16);
    const int levels = static_cast<int>(std::log2(size)) + 1;
    for (int l : {std::numeric_limits<int>::min(), -1, 0, levels + 1, 31, 32, 33, 34, 36, 64, 97,
                  100, std::numeric_limits<int>::max()}) {
      p.levels = l;
      EXPECT_NE(p.validate().find("levels must be in [1, " + std::to_string(levels) + "]"),
                std::string::npos)
          << "size " << size << ", levels " << l << ": " << p.validate();
    }
    for (int l = 1; l <= levels; ++l) {
      p.levels = l;
      EXPECT_EQ(p.validate(), "") << "size " << size << ", levels " << l;
    }
  }
}

TEST(ShaderTimeout, ParsesSecondsInfinityAndRefusesTheRest) {
  EXPECT_EQ(gpu::parseShaderTimeout("120", "--shader-timeout"), 120.0);
  EXPECT_EQ(gpu::parseShaderTimeout("0", "--shader-timeout"), 0.0);
  EXPECT_EQ(gpu::parseShaderTimeout("0.5", "--shader-timeout"), 0.5);
  EXPECT_TRUE(std::isinf(gpu::parseShaderTimeout("inf", "--shader-timeout")));
  EXPECT_EQ(gpu::parseShaderTimeout("1e308", "--shader-timeout"), 1e308);
  for (const char* bad :
       {"", "nan", "-nan", "-1", "-1e308", "-inf", "abc", "5s", "1 ", " ", "1e999x"}) {
    try {
      gpu::parseShaderTimeout(bad, "PBRCHECK_SHADER_TIMEOUT");
      ADD_FAILURE() << "'" << bad << "' accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("PBRCHECK_SHADER_TIMEOUT"), std::string::npos);
      EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
    }
  }
}

}  // namespace
}  // namespace pbrcheck
