// Golden frames: the default scene and a handful of map combinations, rendered by `pbrcheck
// render` exactly as tests/goldens/update.sh renders them, compared with the stored PNGs through
// OpenImageIO's ImageBufAlgo::compare (max and mean difference, PSNR, failing-pixel count against
// the thresholds in tests/goldens/goldens.json), so that an unintended change in rendering fails.
// Regenerate them with `cmake --build build --target update_goldens`.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

fs::path goldensDir() {
  if (const char* d = std::getenv("PBRCHECK_GOLDENS_DIR"); d && *d) return d;
  return fs::path(PBRCHECK_SOURCE_DIR) / "tests/goldens";
}

const nlohmann::json& goldens() {
  static const nlohmann::json j = nlohmann::json::parse(
      test::slurp(fs::path(PBRCHECK_SOURCE_DIR) / "tests/goldens/goldens.json"));
  return j;
}

struct Thresholds {
  double fail_difference, max_failing_fraction, max_difference, max_mean, min_psnr;
};

Thresholds thresholds() {
  const auto& t = goldens()["thresholds"];
  return {t["fail_difference"], t["max_failing_pixel_fraction"], t["max_difference"],
          t["max_mean_difference"], t["min_psnr_db"]};
}

struct Verdict {
  OIIO::ImageBufAlgo::CompareResults r;
  int64_t pixels = 0;
  bool pass = false;
  std::string text;
};

// The two images compared as OpenImageIO compares them, judged against the thresholds.
Verdict judge(const fs::path& rendered, const fs::path& golden) {
  const Thresholds t = thresholds();
  OIIO::ImageBuf a(rendered.string()), b(golden.string());
  Verdict v;
  v.r = OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(t.fail_difference),
                                    static_cast<float>(t.fail_difference));
  v.pixels = int64_t{a.spec().width} * a.spec().height;
  const double failing = static_cast<double>(v.r.nfail) / static_cast<double>(v.pixels);
  v.pass = !v.r.error && a.spec().width == b.spec().width && a.spec().height == b.spec().height &&
           failing <= t.max_failing_fraction && v.r.maxerror <= t.max_difference &&
           v.r.meanerror <= t.max_mean && (v.r.PSNR >= t.min_psnr || std::isinf(v.r.PSNR));
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "max %.4f (<= %.4f), mean %.6f (<= %.6f), PSNR %.1f dB (>= %.1f), %zu failing "
                "pixels (> %.4f) of %lld (<= %.2f%%)",
                v.r.maxerror, t.max_difference, v.r.meanerror, t.max_mean, v.r.PSNR, t.min_psnr,
                v.r.nfail, t.fail_difference, static_cast<long long>(v.pixels),
                100.0 * t.max_failing_fraction);
  v.text = buf;
  return v;
}

std::string renderArgs(const nlohmann::json& c, const fs::path& out) {
  std::string args = "render --quiet -o " + out.string();
  for (const auto& a : goldens()["render"]) {
    args += ' ';
    args += a.get<std::string>();
  }
  for (const auto& s : c["set"]) {
    args += " --set '";  // appended piece by piece: GCC 12 sees a false -Wrestrict in a + b + c
    args += s.get<std::string>();
    args += "'";
  }
  return args;
}

class Golden : public test::TempDirTest, public ::testing::WithParamInterface<size_t> {};

TEST_P(Golden, MatchesTheStoredFrame) {
  const auto& c = goldens()["cases"].at(GetParam());
  const std::string name = c["name"];
  const fs::path golden = goldensDir() / (name + ".png");
  ASSERT_TRUE(fs::exists(golden)) << golden
                                  << " is missing: cmake --build build --target update_goldens";
  const auto r = test::runPbrcheck(renderArgs(c, dir_ / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Verdict v = judge(dir_ / "out/frame.png", golden);
  EXPECT_TRUE(v.pass) << name << " (" << c["about"].get<std::string>() << ") differs from "
                      << golden << ": " << v.text
                      << "\nIf the change is intended: cmake --build build --target update_goldens";
  std::cout << "[ golden   ] " << name << ": " << v.text << "\n";
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::Range(size_t{0}, goldens()["cases"].size()),
                         [](const auto& p) {
                           return std::string(goldens()["cases"][p.param]["name"]);
                         });

// The thresholds are tight enough to fail a small unintended change: the default scene with the
// roughness factor down by 10% fails its golden.
class GoldenRule : public test::TempDirTest {};

TEST_F(GoldenRule, FailsASmallChange) {
  nlohmann::json c = goldens()["cases"][0];
  ASSERT_EQ(c["name"], "default");
  c["set"].push_back("entities.sphere.material.roughness=0.9");
  const auto r = test::runPbrcheck(renderArgs(c, dir_ / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Verdict v = judge(dir_ / "out/frame.png", goldensDir() / "default.png");
  EXPECT_FALSE(v.pass) << "a 10% roughness change passed: " << v.text;
  std::cout << "[ golden   ] default, roughness 0.9: " << v.text << "\n";
}

}  // namespace
}  // namespace pbrcheck
