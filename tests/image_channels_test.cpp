// The channels of an image file that pbrcheck reads (io/image_channels.h): a layered OpenEXR's
// unnamed layer, or its only layer with colour, named in Image::source_channels; several colour
// layers with none unnamed, CIE XYZ, and multi-part files refused with the file named.
#include "io/image_channels.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <functional>

#include "io/error.h"
#include "io/image_io.h"
#include "support/errors.h"
#include "support/fixtures.h"

namespace pbrcheck {
namespace {

using ::testing::HasSubstr;
using Names = std::vector<std::string>;

using test::errorOf;

// A 3 x 2 image whose channel c holds 10 c + the texel's index: each value says where it came from.
Image numbered(int channels) {
  Image image = Image::zeros(3, 2, channels);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < channels; ++c) image.at(x, y, c) = 10.0f * c + (y * 3 + x) * 0.1f;
  return image;
}

class ImageChannelsTest : public test::TempDirTest {
 protected:
  // An EXR of channels `names` (each numbered as above), read back as RGBA.
  Image roundTrip(const Names& names) {
    writeExr(path("in.exr"), numbered(static_cast<int>(names.size())),
             {.half = false, .channel_names = names});
    return readImage(path("in.exr"), {.channels = 4});
  }
  // The value channel `name` of `names` was written with, at texel (x, 0).
  static float written(const Names& names, const std::string& name, int x) {
    const auto c = std::find(names.begin(), names.end(), name) - names.begin();
    return numbered(static_cast<int>(names.size())).at(x, 0, static_cast<int>(c));
  }
};

TEST_F(ImageChannelsTest, AFileWithoutLayersGivesItsColourThenAlpha) {
  const ChannelChoice c = chooseChannels({"Z", "A", "B", "G", "R"}, 1, "f.exr");
  EXPECT_EQ(c.picked, (std::vector<int>{4, 3, 2, 1}));
  EXPECT_EQ(c.alpha, 3);
  EXPECT_EQ(c.names, (Names{"R", "G", "B", "A"}));
  // Names it does not know: the first four, OpenImageIO's alpha among them.
  const ChannelChoice unknown = chooseChannels({"c0", "c1", "c2", "c3", "c4"}, 1, "f.tif");
  EXPECT_EQ(unknown.picked, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(unknown.alpha, 1);
}

TEST_F(ImageChannelsTest, TheUnnamedLayerIsTheImageWhereItHasColour) {
  const Names names = {"A", "B", "G", "R", "diffuse.B", "diffuse.G", "diffuse.R"};
  const Image image = roundTrip(names);
  EXPECT_EQ(image.source_channels, (Names{"R", "G", "B", "A"}));
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(image.at(x, 0, 0), written(names, "R", x));
    EXPECT_EQ(image.at(x, 0, 2), written(names, "B", x));
    EXPECT_EQ(image.at(x, 0, 3), written(names, "A", x));
  }
}

TEST_F(ImageChannelsTest, TheOnlyLayerWithColourIsReadAndNamed) {
  const Names names = {"depth.Z", "diffuse.A", "diffuse.B", "diffuse.G", "diffuse.R"};
  const Image image = roundTrip(names);
  EXPECT_EQ(image.source_channels, (Names{"diffuse.R", "diffuse.G", "diffuse.B", "diffuse.A"}));
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(image.at(x, 0, 0), written(names, "diffuse.R", x));
    EXPECT_EQ(image.at(x, 0, 1), written(names, "diffuse.G", x));
    EXPECT_EQ(image.at(x, 0, 2), written(names, "diffuse.B", x));
    EXPECT_EQ(image.at(x, 0, 3), written(names, "diffuse.A", x));
  }
}

TEST_F(ImageChannelsTest, ALuminanceLayerIsReadAsGrey) {
  const ChannelChoice c = chooseChannels({"depth.Z", "beauty.Y"}, -1, "f.exr");
  EXPECT_EQ(c.picked, (std::vector<int>{1}));
  EXPECT_EQ(c.names, (Names{"beauty.Y"}));
}

TEST_F(ImageChannelsTest, SeveralColourLayersWithNoneUnnamedAreAmbiguous) {
  const std::string e = errorOf([&] {
    roundTrip({"diffuse.B", "diffuse.G", "diffuse.R", "specular.B", "specular.G", "specular.R"});
  });
  EXPECT_THAT(e, HasSubstr(path("in.exr") + ": 2 layers hold colour (diffuse, specular)"));
  EXPECT_THAT(e, HasSubstr("ambiguous"));
}

TEST_F(ImageChannelsTest, CieXyzIsNotTakenAsRgb) {
  EXPECT_THAT(errorOf([&] {
                roundTrip({"X", "Y", "Z"});
              }),
              HasSubstr(path("in.exr") + ": the channels are CIE X, Y, Z, not R, G, B"));
  EXPECT_THAT(errorOf([&] {
                roundTrip({"scan.X", "scan.Y", "scan.Z"});
              }),
              HasSubstr("of layer \"scan\" are CIE X, Y, Z"));
  // A Z (depth) beside R, G, B is not XYZ.
  EXPECT_EQ(roundTrip({"B", "G", "R", "Z"}).source_channels, (Names{"R", "G", "B"}));
}

TEST_F(ImageChannelsTest, AMultiPartExrIsRefusedWithItsParts) {
  const std::string file = path("parts.exr");
  auto out = OIIO::ImageOutput::create(file);
  ASSERT_TRUE(out && out->supports("multiimage"));
  OIIO::ImageSpec specs[2] = {OIIO::ImageSpec(4, 2, 3, OIIO::TypeDesc::FLOAT),
                              OIIO::ImageSpec(4, 2, 1, OIIO::TypeDesc::FLOAT)};
  specs[0].attribute("oiio:subimagename", "rgba");
  specs[1].attribute("oiio:subimagename", "depth");
  specs[1].channelnames = {"Z"};
  const std::vector<float> texels(4 * 2 * 3, 0.5f);
  ASSERT_TRUE(out->open(file, 2, specs)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, texels.data())) << out->geterror();
  ASSERT_TRUE(out->open(file, specs[1], OIIO::ImageOutput::AppendSubimage)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, texels.data())) << out->geterror();
  ASSERT_TRUE(out->close());
  EXPECT_THAT(errorOf([&] { readImage(file); }),
              HasSubstr(file + ": a multi-part image (2 parts: rgba, depth)"));
}

}  // namespace
}  // namespace pbrcheck
