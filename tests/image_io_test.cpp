// Image input and output (io/image_io.h): round trips through EXR, Radiance HDR and PNG, channel
// conversion, the error for every kind of bad file, atomic writes and pixel hashes. Every file is
// made here, in a fresh folder per test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/error.h"
#include "io/image_io.h"
#include "support/errors.h"
#include "support/fixtures.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Distinct, arbitrary texel values in [0.001, 100), different in every channel.
Image pattern(int width, int height, int channels) {
  Image image{width, height, channels, {}};
  image.pixels.resize(static_cast<size_t>(width) * height * channels);
  uint32_t state = 12345;
  for (float& v : image.pixels) {
    state = state * 1664525u + 1013904223u;  // an LCG: the same values on every machine
    v = 0.001f + 100.0f * static_cast<float>(state >> 8) / 16777216.0f;
  }
  return image;
}

// Uniform noise in [0, 1): incompressible, so that a file cut in half has lost pixel data.
Image noise(int width, int height, int channels) {
  Image image = pattern(width, height, channels);
  for (float& v : image.pixels) v = std::fmod(v, 1.0f);
  return image;
}

using test::errorOf;

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void truncateToHalf(const std::string& path) {
  const std::string bytes = readBytes(path);
  writeBytes(path, bytes.substr(0, bytes.size() / 2));
}

// For inputs in formats or settings that writeExr and writePng do not make.
void writeWithOiio(const std::string& path, const Image& image, OIIO::TypeDesc format,
                   const std::function<void(OIIO::ImageSpec&)>& configure = {}) {
  OIIO::ImageSpec spec(image.width, image.height, image.channels, format);
  if (configure) configure(spec);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data())) << out->geterror();
  ASSERT_TRUE(out->close()) << out->geterror();
}

// A Radiance header (Y down the rows, X along them) followed by `data`.
std::string radiance(const std::string& size_line, const std::string& data) {
  return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + size_line + "\n" + data;
}

class ImageIoTest : public test::TempDirTest {
 protected:
  std::vector<std::string> filesIn() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      names.push_back(entry.path().filename().string());
    return names;
  }
};

TEST_F(ImageIoTest, Float32ExrRoundTripIsExact) {
  const Image image = pattern(13, 7, 4);
  writeExr(path("a.exr"), image, {.half = false});
  const Image back = readImage(path("a.exr"), {.channels = 4});
  EXPECT_EQ(back.width, 13);
  EXPECT_EQ(back.height, 7);
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(ImageIoTest, HalfExrRoundTripIsWithinHalfPrecision) {
  const Image image = pattern(13, 7, 3);
  writeExr(path("a.exr"), image);
  const Image back = readImage(path("a.exr"));
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  // 11 significant bits, rounded to nearest; every value is a normal half.
  for (size_t i = 0; i < image.pixels.size(); ++i)
    EXPECT_LE(std::abs(back.pixels[i] - image.pixels[i]), std::ldexp(image.pixels[i], -11)) << i;
  EXPECT_NE(back.pixels, image.pixels) << "stored as half, not as float";
}

TEST_F(ImageIoTest, ExrAttributesEnvmapAndChannelNamesReadBack) {
  writeExr(path("latlong.exr"), pattern(16, 8, 3),
           {.attributes = {{"pbrcheck:commit", "abc123"}, {"compression", "none"}},
            .envmap = "latlong"});
  auto in = OIIO::ImageInput::open(path("latlong.exr"));
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.get_string_attribute("pbrcheck:commit"), "abc123");
  // OpenImageIO reads the EXR envmap attribute back as its textureformat.
  EXPECT_EQ(spec.get_string_attribute("textureformat"), "LatLong Environment");
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip") << "not the caller's";
  EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.channelnames, (std::vector<std::string>{"R", "G", "B"}));

  writeExr(path("cube.exr"), pattern(4, 24, 4), {.half = false, .envmap = "cube"});
  in = OIIO::ImageInput::open(path("cube.exr"));
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_EQ(in->spec().get_string_attribute("textureformat"), "CubeFace Environment");
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(in->spec().alpha_channel, 3);

  writeExr(path("grey.exr"), pattern(4, 4, 1), {.channel_names = {"Y"}});
  in = OIIO::ImageInput::open(path("grey.exr"));
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"Y"}));
  EXPECT_FALSE(in->spec().find_attribute("textureformat")) << "no envmap asked for";
}

TEST_F(ImageIoTest, MalformedWriteRequestsAreProgrammingErrors) {
  EXPECT_THROW(writeExr(path("a.exr"), pattern(4, 8, 3), {.envmap = "cube"}), std::invalid_argument)
      << "a cube map is W x 6W";
  EXPECT_THROW(writeExr(path("a.exr"), pattern(4, 4, 3), {.envmap = "sphere"}),
               std::invalid_argument);
  EXPECT_THROW(writeExr(path("a.exr"), pattern(4, 4, 3), {.channel_names = {"R", "G"}}),
               std::invalid_argument);
  Image wrong = pattern(4, 4, 3);
  wrong.pixels.pop_back();
  EXPECT_THROW(writeExr(path("a.exr"), wrong), std::invalid_argument);
  EXPECT_THROW(readImage(path("a.exr"), {.channels = 2}), std::invalid_argument);
  EXPECT_TRUE(filesIn().empty());
}

TEST_F(ImageIoTest, RadianceHdrReadsBackWithinRgbePrecision) {
  const Image image = pattern(9, 5, 3);
  writeWithOiio(path("a.hdr"), image, OIIO::TypeDesc::FLOAT);
  const Image back = readImage(path("a.hdr"));
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  // RGBE: an 8-bit mantissa per channel under the exponent of the pixel's largest channel.
  for (size_t p = 0; p < image.pixels.size(); p += 3) {
    const float largest = std::max({image.pixels[p], image.pixels[p + 1], image.pixels[p + 2]});
    for (size_t c = p; c < p + 3; ++c)
      EXPECT_LE(std::abs(back.pixels[c] - image.pixels[c]), largest / 128) << c;
  }
}

TEST_F(ImageIoTest, GreyIsReplicatedAlphaDroppedOrAddedAsAsked) {
  const Image grey = pattern(5, 3, 1);
  writeExr(path("grey.exr"), grey, {.half = false, .channel_names = {"Y"}});
  const Image rgb_from_grey = readImage(path("grey.exr"), {.channels = 3});
  const Image rgba_from_grey = readImage(path("grey.exr"), {.channels = 4});
  const Image rgba = pattern(5, 3, 4);
  writeExr(path("rgba.exr"), rgba, {.half = false});
  const Image rgb_from_rgba = readImage(path("rgba.exr"), {.channels = 3});
  const Image one_from_rgba = readImage(path("rgba.exr"), {.channels = 1});
  const Image rgb = pattern(5, 3, 3);
  writeExr(path("rgb.exr"), rgb, {.half = false});
  const Image rgba_from_rgb = readImage(path("rgb.exr"), {.channels = 4});

  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(rgb_from_grey.at(x, y, c), grey.at(x, y, 0));
        EXPECT_EQ(rgba_from_grey.at(x, y, c), grey.at(x, y, 0));
        EXPECT_EQ(rgb_from_rgba.at(x, y, c), rgba.at(x, y, c));
        EXPECT_EQ(rgba_from_rgb.at(x, y, c), rgb.at(x, y, c));
      }
      EXPECT_EQ(rgba_from_grey.at(x, y, 3), 1.0f);
      EXPECT_EQ(rgba_from_rgb.at(x, y, 3), 1.0f);
      EXPECT_EQ(one_from_rgba.at(x, y, 0), rgba.at(x, y, 0));
    }
  }
  EXPECT_EQ(rgb_from_grey.channels, 3);
  EXPECT_EQ(rgba_from_grey.channels, 4);
  EXPECT_EQ(rgb_from_rgba.channels, 3);
  EXPECT_EQ(one_from_rgba.channels, 1);
  EXPECT_EQ(rgba_from_rgb.channels, 4);
}

// Two channels are grey and alpha where the file says the second is alpha (PNG), and red and
// green otherwise (a split-sum LUT); channels past RGBA (an EXR's depth, say) are ignored.
TEST_F(ImageIoTest, TwoChannelAndManyChannelFilesMapByTheirAlpha) {
  Image grey_alpha{2, 1, 2, {0.2f, 0.6f, 0.4f, 1.0f}};
  writePng(path("ya.png"), grey_alpha);
  const Image ya = readImage(path("ya.png"), {.channels = 4});
  for (int x = 0; x < 2; ++x) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ya.at(x, 0, c), grey_alpha.at(x, 0, 0), 0.5f / 255);
    EXPECT_NEAR(ya.at(x, 0, 3), grey_alpha.at(x, 0, 1), 0.5f / 255);
  }

  const Image lut = pattern(3, 2, 2);
  writeExr(path("lut.exr"), lut, {.half = false});
  const Image rg = readImage(path("lut.exr"), {.channels = 4});
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(rg.at(x, 1, 0), lut.at(x, 1, 0));
    EXPECT_EQ(rg.at(x, 1, 1), lut.at(x, 1, 1));
    EXPECT_EQ(rg.at(x, 1, 2), 0.0f);
    EXPECT_EQ(rg.at(x, 1, 3), 1.0f);
  }

  const Image deep = pattern(3, 2, 5);
  writeExr(path("rgbaz.exr"), deep, {.half = false, .channel_names = {"R", "G", "B", "A", "Z"}});
  const Image rgba = readImage(path("rgbaz.exr"), {.channels = 4});
  for (int c = 0; c < 4; ++c) EXPECT_EQ(rgba.at(2, 1, c), deep.at(2, 1, c));
}

TEST_F(ImageIoTest, PngIsClampedRoundedAndReadAsStoredWithUnassociatedAlpha) {
  Image image{4, 1, 4, {}};
  image.pixels = {0.2f,   0.4f,   0.6f,   0.5f,  // colour not divided by alpha on write nor
                  -0.5f,  2.0f,   NAN,    0.0f,  // multiplied on read, even at alpha 0
                  0.5f,   0.25f,  1.0f,   1.0f,  //
                  0.003f, 0.006f, 0.999f, 0.25f};
  writePng(path("a.png"), image);
  const Image back = readImage(path("a.png"), {.channels = 4});
  const std::vector<int> bytes = {51,  102, 153, 128, 0, 255, 0,   0,
                                  128, 64,  255, 255, 1, 2,   255, 64};
  ASSERT_EQ(back.pixels.size(), bytes.size());
  for (size_t i = 0; i < bytes.size(); ++i)
    EXPECT_NEAR(back.pixels[i], bytes[i] / 255.0f, 1e-6f) << i;
}

TEST_F(ImageIoTest, UnreadableFilesAreNamedWithTheReason) {
  EXPECT_EQ(errorOf([&] { readImage(path("missing.exr")); }),
            path("missing.exr") + ": cannot read: No such file or directory");
  EXPECT_EQ(errorOf([&] { readImage(dir_); }), dir_.string() + ": cannot read: is a directory");

  writeBytes(path("text.hdr"), "not an image\n");
  const std::string text = errorOf([&] { readImage(path("text.hdr")); });
  EXPECT_THAT(text, StartsWith(path("text.hdr") + ": cannot read: ")) << text;
  EXPECT_THAT(text, ::testing::Not(HasSubstr("\n")));

  writeBytes(path("text.xyz"), "not an image\n");
  EXPECT_THAT(errorOf([&] { readImage(path("text.xyz")); }),
              StartsWith(path("text.xyz") + ": cannot read: OpenImageIO could not find a format"));
}

TEST_F(ImageIoTest, TruncatedAndCorruptFilesAreCorrupt) {
  writeExr(path("cut.exr"), noise(256, 256, 3));
  writePng(path("cut.png"), noise(256, 256, 3));
  writeWithOiio(path("cut.jpg"), noise(256, 256, 3), OIIO::TypeDesc::UINT8);
  for (const char* name : {"cut.exr", "cut.png", "cut.jpg"}) {
    ASSERT_NO_THROW(readImage(path(name))) << "whole, " << name << " reads";
    truncateToHalf(path(name));
    const std::string error = errorOf([&] { readImage(path(name)); });
    EXPECT_THAT(error, StartsWith(path(name) + ": corrupt or truncated image: ")) << error;
    EXPECT_THAT(error, ::testing::Not(HasSubstr("\n")));
  }
  // A run-length-encoded scanline must start with its width (0x02 0x02 then 16 bits).
  writeBytes(path("bad_rle.hdr"), radiance("-Y 8 +X 64", std::string("\x02\x02\x00\x3f", 4) +
                                                             std::string(64 * 4 * 8, '\x7f')));
  EXPECT_THAT(errorOf([&] { readImage(path("bad_rle.hdr")); }),
              StartsWith(path("bad_rle.hdr") + ": corrupt or truncated image: "));
  writeBytes(path("short.hdr"), radiance("-Y 8 +X 64", std::string(100, '\x7f')));
  EXPECT_THAT(errorOf([&] { readImage(path("short.hdr")); }),
              StartsWith(path("short.hdr") + ": corrupt or truncated image: "));
}

TEST_F(ImageIoTest, FirstBadTexelInRowMajorOrderIsNamed) {
  const auto withTexel = [&](const std::string& name, float v) {
    Image image = pattern(8, 6, 3);
    image.at(3, 2, 1) = v;
    image.at(7, 2, 0) = v;  // later in the row
    image.at(0, 4, 0) = v;  // a later row
    writeExr(path(name), image, {.half = false});
    return path(name);
  };
  const std::string nan = withTexel("nan.exr", NAN);
  EXPECT_EQ(errorOf([&] { readImage(nan); }), nan + ": texel (3, 2) channel 1 is NaN");
  const std::string inf = withTexel("inf.exr", INFINITY);
  EXPECT_EQ(errorOf([&] { readImage(inf); }), inf + ": texel (3, 2) channel 1 is +Inf");
  const std::string minus_inf = withTexel("minus_inf.exr", -INFINITY);
  EXPECT_EQ(errorOf([&] { readImage(minus_inf); }), minus_inf + ": texel (3, 2) channel 1 is -Inf");
  const std::string negative = withTexel("negative.exr", -0.5f);
  EXPECT_EQ(errorOf([&] { readImage(negative); }),
            negative + ": texel (3, 2) channel 1 is negative (-0.5)");

  EXPECT_TRUE(std::isnan(readImage(nan, {.require_finite = false}).at(3, 2, 1)));
  EXPECT_EQ(readImage(negative, {.require_nonnegative = false}).at(3, 2, 1), -0.5f);
  EXPECT_EQ(errorOf([&] { readImage(minus_inf, {.require_finite = false}); }),
            minus_inf + ": texel (3, 2) channel 1 is negative (-inf)");
  EXPECT_EQ(readImage(withTexel("minus_zero.exr", -0.0f)).at(3, 2, 1), 0.0f) << "-0 is not < 0";
}

TEST_F(ImageIoTest, InMemoryImagesAreCheckedTheSameWay) {
  Image image = pattern(8, 6, 4);
  EXPECT_NO_THROW(validateTexels(image, "sky", {}));
  image.at(5, 1, 3) = NAN;
  EXPECT_EQ(errorOf([&] { validateTexels(image, "sky", {}); }),
            "sky: texel (5, 1) channel 3 is NaN");
  EXPECT_EQ(errorOf([&] { validateTexels(Image{}, "sky", {}); }), "sky: zero-sized image (0 x 0)");
  EXPECT_EQ(errorOf([&] { validateTexels(pattern(8, 6, 1), "sky", {.max_pixels = 47}); }),
            "sky: image of 8 x 6 is too large (limit 47 pixels)");
}

// Sizes come from the header: a claim of 10^10 pixels (120 GB as float RGB) in a file of a few
// bytes is refused without trying to allocate it.
TEST_F(ImageIoTest, OversizedAndZeroSizedHeadersAreRefusedBeforeReadingPixels) {
  writeBytes(path("huge.hdr"), radiance("-Y 100000 +X 100000", std::string(64, '\x7f')));
  EXPECT_EQ(
      errorOf([&] { readImage(path("huge.hdr")); }),
      path("huge.hdr") + ": image of 100000 x 100000 is too large (limit 32768 pixels a side)");
  writeBytes(path("wide.hdr"), radiance("-Y 20000 +X 20000", std::string(64, '\x7f')));
  EXPECT_EQ(errorOf([&] { readImage(path("wide.hdr")); }),
            path("wide.hdr") + ": image of 20000 x 20000 is too large (limit 268435456 pixels)");
  writeExr(path("small.exr"), pattern(16, 16, 3));
  EXPECT_EQ(errorOf([&] { readImage(path("small.exr"), {.max_dimension = 15}); }),
            path("small.exr") + ": image of 16 x 16 is too large (limit 15 pixels a side)");

  writeBytes(path("empty.hdr"), radiance("-Y 0 +X 0", ""));
  EXPECT_EQ(errorOf([&] { readImage(path("empty.hdr")); }),
            path("empty.hdr") + ": zero-sized image (0 x 0)");
  writeBytes(path("flat.hdr"), radiance("-Y 0 +X 16", ""));
  EXPECT_EQ(errorOf([&] { readImage(path("flat.hdr")); }),
            path("flat.hdr") + ": zero-sized image (16 x 0)");
}

// An OpenEXR attribute that claims more bytes than the file has is refused before OpenEXR sees it
// (OpenEXR 3.1 allocated the claimed size first: 1.8 GB for a 429-byte file, found by
// fuzz/environment_fuzzer.cpp), whatever the file's name.
TEST_F(ImageIoTest, ExrAttributeLargerThanTheFileIsRefusedBeforeOpenExrAllocatesIt) {
  writeExr(path("good.exr"), pattern(4, 2, 3), {.attributes = {{"capDate", "2026:12:13"}}});
  std::string bytes = readBytes(path("good.exr"));
  const std::string attribute("capDate\0string\0", 15);
  const size_t at = bytes.find(attribute);
  ASSERT_NE(at, std::string::npos);
  const int32_t claimed = 1852795155;
  bytes.replace(at + attribute.size(), 4, reinterpret_cast<const char*>(&claimed), 4);
  writeBytes(path("claims.exr"), bytes);
  writeBytes(path("claims.png"), bytes);
  for (const char* name : {"claims.exr", "claims.png"})
    EXPECT_EQ(errorOf([&] { readImage(path(name)); }),
              path(name) + ": corrupt or truncated image: OpenEXR attribute \"capDate\" claims " +
                  "1852795155 bytes, the file has " + std::to_string(bytes.size()));
  EXPECT_NO_THROW(readImage(path("good.exr")));
}

TEST_F(ImageIoTest, WriteIntoMissingFolderFailsAndCreatesNothing) {
  const fs::path target = dir_ / "no" / "such" / "a.exr";
  EXPECT_THAT(errorOf([&] { writeExr(target, pattern(4, 4, 3)); }),
              StartsWith(target.string() + ": cannot write: "));
  EXPECT_THAT(errorOf([&] { writePng(target, pattern(4, 4, 3)); }),
              StartsWith(target.string() + ": cannot write: "));
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  EXPECT_TRUE(filesIn().empty());
}

TEST_F(ImageIoTest, FailedEncodingLeavesNothing) {
  const std::string error = errorOf([&] { writePng(path("a.png"), pattern(4, 4, 5)); });
  EXPECT_THAT(error, StartsWith(path("a.png") + ": cannot write: ")) << error;
  EXPECT_TRUE(filesIn().empty());
}

TEST_F(ImageIoTest, SuccessfulWritesLeaveOnlyTheirFiles) {
  writeExr(path("a.exr"), pattern(4, 4, 3));
  writeExr(path("a.exr"), pattern(4, 4, 3), {.half = false});  // replaced in place
  writePng(path("b.png"), noise(4, 4, 3));
  std::vector<std::string> files = filesIn();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"a.exr", "b.png"}));
  EXPECT_EQ(readImage(path("a.exr")).pixels, pattern(4, 4, 3).pixels) << "the second write";
}

TEST_F(ImageIoTest, PixelHashDependsOnPixelsAloneNotOnFileMetadataOrCompression) {
  const Image image = pattern(16, 8, 3);
  writeExr(path("zip.exr"), image, {.half = false, .attributes = {{"note", "one"}}});
  writeWithOiio(path("piz.exr"), image, OIIO::TypeDesc::FLOAT, [](OIIO::ImageSpec& spec) {
    spec.attribute("compression", "piz");
    spec.attribute("note", "two");
    spec.attribute("textureformat", "LatLong Environment");
  });
  ASSERT_NE(readBytes(path("zip.exr")), readBytes(path("piz.exr")));
  const std::string hash = pixelHash(readImage(path("zip.exr")));
  EXPECT_EQ(pixelHash(readImage(path("piz.exr"))), hash);
  EXPECT_EQ(pixelHash(image), hash);
  EXPECT_EQ(hash.size(), 40u) << "SHA-1 in hex";

  Image changed = image;
  changed.at(15, 7, 2) = std::nextafter(changed.at(15, 7, 2), 1000.0f);
  EXPECT_NE(pixelHash(changed), hash);
  Image reshaped = image;
  reshaped.width = 8;
  reshaped.height = 16;
  EXPECT_NE(pixelHash(reshaped), hash) << "the same values in another shape";
}

}  // namespace
}  // namespace pbrcheck
