// `pbrcheck bake` as a user runs it: the files, their metadata, determinism, and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <OpenImageIO/imageio.h>

#include "io/image_io.h"
#include "support/assets.h"
#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

using test::runPbrcheck;
const std::string kSmall =
    " --size 32 --dfg-size 32 --dfg-samples 256 --irradiance-size 8 --irradiance-source-size 16";

class BakeCli : public test::TempDirTest {};

TEST_F(BakeCli, WritesEveryLevelTheTableTheIrradianceAndBakeJson) {
  const auto r = runPbrcheck("bake builtin:studio -o " + path("out") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"dfg.exr", "prefiltered_0.exr", "prefiltered_4.exr", "irradiance.exr", "bake.json"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / f)) << f;
  const auto doc = test::readResult(path("out/bake.json"));
  const check::StageResult* bake = doc.stage("bake");
  ASSERT_NE(bake, nullptr);
  EXPECT_EQ(bake->parameters["bake"]["size"].get<int>(), 32);
  EXPECT_EQ(bake->parameters["bake"]["level_roughness"].size(), 5u);
  ASSERT_NE(bake->image("dfg"), nullptr);
  EXPECT_EQ(bake->image("dfg")->file, "dfg.exr");
  EXPECT_FALSE(bake->image("dfg")->pixel_sha1.empty());
  EXPECT_EQ(bake->images.size(), 7u) << "dfg, five levels, irradiance";
  // The table's axes are stated in the file.
  auto in = OIIO::ImageInput::open(path("out/dfg.exr"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("pbrcheck:x_axis"), "NoV = (x + 0.5) / width");
  EXPECT_NE(in->spec().get_string_attribute("pbrcheck:y_axis").find("perceptual roughness"),
            std::string::npos);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
}

// Reproducible: the same inputs give the same pixels, bake after bake.
TEST_F(BakeCli, TwoBakesGiveIdenticalPixels) {
  ASSERT_EQ(runPbrcheck("bake builtin:sky -o " + path("a") + kSmall + " --quiet").exit_code, 0);
  ASSERT_EQ(runPbrcheck("bake builtin:sky -o " + path("b") + kSmall + " --quiet").exit_code, 0);
  const auto a = nlohmann::json::parse(test::slurp(path("a/bake.json")));
  const auto b = nlohmann::json::parse(test::slurp(path("b/bake.json")));
  EXPECT_EQ(a["stages"][0]["images"], b["stages"][0]["images"]);
  EXPECT_EQ(a["stages"][0]["parameters"], b["stages"][0]["parameters"]);
}

// A baked level is an environment again (a six-face strip).
TEST_F(BakeCli, ABakedLevelBakesAgain) {
  ASSERT_EQ(runPbrcheck("bake builtin:gradient -o " + path("a") + kSmall + " --quiet").exit_code,
            0);
  const auto r =
      runPbrcheck("bake " + path("a/prefiltered_0.exr") + " -o " + path("b") + kSmall + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(BakeCli, BadInputExitsWithTwoAndWritesNothing) {
  const auto missing = runPbrcheck("bake " + path("none.hdr") + " -o " + path("out"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.hdr"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(path("out")));
  EXPECT_EQ(runPbrcheck("bake builtin:nope -o " + path("out")).exit_code, 2);
  const auto size = runPbrcheck("bake builtin:sky -o " + path("out") + " --size 100");
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.err.find("power of two"), std::string::npos) << size.err;
  const auto loop =
      runPbrcheck("bake builtin:sky -o " + path("out") + " --irradiance-source-size 128");
  EXPECT_EQ(loop.exit_code, 2);
  EXPECT_NE(loop.err.find("65535"), std::string::npos) << loop.err;
  EXPECT_EQ(runPbrcheck("bake builtin:sky -o " + path("out") + " --lod-mapping cubic").exit_code,
            2);
  // 33 levels passed validation through an undefined shift, then failed writing level 5.
  for (const char* levels : {"33", "34", "36", "97", "100"}) {
    const auto r = runPbrcheck("bake builtin:sky -o " + path("out") + " --levels " + levels);
    EXPECT_EQ(r.exit_code, 2) << levels << ": " << r.err;
    EXPECT_NE(r.err.find("levels must be in [1, 9] for size 256"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(path("out")));
}

// Of a layered OpenEXR the one layer with colour is baked, and bake.json names its channels.
TEST_F(BakeCli, TheLayerOfALayeredExrIsNamedInBakeJson) {
  Image layered = Image::zeros(16, 8, 4);
  for (size_t i = 0; i < layered.pixels.size(); ++i) layered.pixels[i] = (i % 4) == 0 ? 9.0f : 0.5f;
  writeExr(path("layered.exr"), layered,
           {.half = false, .channel_names = {"depth.Z", "diffuse.B", "diffuse.G", "diffuse.R"}});
  const auto r = runPbrcheck("bake " + path("layered.exr") + " -o " + path("out") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::readResult(path("out/bake.json"));
  EXPECT_EQ(doc.stage("bake")->parameters["source_image"]["channels"],
            nlohmann::json({"diffuse.R", "diffuse.G", "diffuse.B"}));
  const auto builtin = runPbrcheck("bake builtin:sky -o " + path("sky") + kSmall + " --quiet");
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  EXPECT_TRUE(test::readResult(path("sky/bake.json"))
                  .stage("bake")
                  ->parameters["source_image"]["channels"]
                  .empty());
}

// A real HDR environment (Poly Haven's rooitou_park, with its 69 000-unit sun) from
// ../shared/assets, at the default parameters.
TEST_F(BakeCli, RealHdrEnvironment) {
  PBRCHECK_REQUIRE_ASSET(hdr, "env/rooitou_park_1k.hdr");
  const auto r = runPbrcheck("bake " + hdr.string() + " -o " + path("out") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::readResult(path("out/bake.json"));
  EXPECT_EQ(doc.stage("bake")->parameters["source_image"]["width"].get<int>(), 1024);
}

}  // namespace
}  // namespace pbrcheck
