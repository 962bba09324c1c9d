// Images in and out, through OpenImageIO: every file is read as linear float texels, checked
// (size from the header before any pixel is read, then every texel), and named in its errors.
// Outputs are OpenEXR (the results) and 8-bit PNG (for looking at), written atomically like every
// other output (io/files.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace pbrcheck {

// Linear float images, row-major, row 0 at the top, channels interleaved.
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // width * height * channels
  // Set by readImage for a file of 8- or 16-bit integer texels in a display encoding (OpenImageIO's
  // oiio:ColorSpace sRGB, or none: PNG and JPEG): the values are as stored, sRGB-encoded, and a
  // reader that needs radiance decodes them (ibl::loadEnvironment does).
  bool srgb_encoded = false;
  // Set by readImage: the file's channels the image was read from, in order ("R", "G", "B"; a
  // layered OpenEXR's "diffuse.R", ...: io/image_channels.h).
  std::vector<std::string> source_channels;

  // width x height x channels zeros.
  static Image zeros(int w, int h, int c) {
    return {w, h, c, std::vector<float>(static_cast<size_t>(w) * h * c, 0.0f)};
  }

  float& at(int x, int y, int c) {
    return pixels[(static_cast<size_t>(y) * width + x) * channels + c];
  }
  float at(int x, int y, int c) const {
    return pixels[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

struct ImageReadOptions {
  // Result channels: 1 (the first colour channel), 3 (RGB: grey replicated, alpha dropped, a
  // missing blue is 0) or 4 (RGBA, alpha 1 added where absent).
  int channels = 3;
  bool require_finite = true;             // a NaN or Inf texel is an error
  bool require_nonnegative = true;        // a negative texel is an error
  int64_t max_pixels = int64_t{1} << 28;  // larger images are refused before any pixel is read
  int max_dimension = 32768;
};

// The sRGB transfer function and its inverse (IEC 61966-2-1).
double srgbToLinear(double v);
double linearToSrgb(double v);

// Reads any file OpenImageIO reads (.hdr, .exr, .png, .jpg, ...), converted to float, at full
// resolution; one layer of a layered OpenEXR (io/image_channels.h). 8-bit sRGB files (png/jpg) are
// returned as stored, with no colour conversion and alpha not premultiplied; the colour space is
// the caller's choice. Throws InputError with a message that starts with the path and names the
// problem:
//   "PATH: cannot read: REASON" (missing file, not an image, unknown format)
//   "PATH: corrupt or truncated image: REASON" (the header reads but the pixels do not)
//   "PATH: zero-sized image (W x H)"
//   "PATH: a multi-part image (N parts: ...)", "PATH: N layers hold colour (...)", "PATH: the
//   channels are CIE X, Y, Z, not R, G, B"
//   "PATH: image of W x H is too large (limit ...)", from the header, before reading pixels
//   "PATH: texel (x, y) channel c is NaN" / "is +Inf" / "is -Inf" / "is negative (-0.5)", the
//   first bad texel in row-major order.
Image readImage(const std::filesystem::path& path, const ImageReadOptions& options = {});

// Checks an image already in memory the way readImage checks a file (size limits, then texels);
// `name` stands for the path in messages. `options.channels` is not used.
void validateTexels(const Image& image, const std::string& name, const ImageReadOptions& options);

struct ExrWriteOptions {
  bool half = true;  // 16-bit float (values beyond ±65504 become ±Inf), else 32-bit float
  std::vector<std::string> channel_names;  // empty: R, G, B, A by channel count
  std::vector<std::pair<std::string, std::string>> attributes;  // EXR string attributes
  std::string envmap;  // "", "latlong" or "cube" (faces stacked vertically: height = 6 width)
};

// Writes an OpenEXR file (ZIP compression). The file is encoded in memory and written through
// writeFileAtomic, so that no half-written file is ever visible: InputError "PATH: cannot write:
// REASON" on failure, and nothing is left behind. OpenEXR keeps channels sorted by name and
// OpenImageIO returns R, G, B, A first, so names outside RGBA come back in alphabetical order.
void writeExr(const std::filesystem::path& path, const Image& image,
              const ExrWriteOptions& options = {});

// 8-bit PNG, 1 to 4 channels: values clamped to [0, 1] and rounded (NaN is 0), no colour
// conversion, alpha stored as given (not divided out). Written like writeExr.
void writePng(const std::filesystem::path& path, const Image& image);

// A one-channel image of values in [0, 1] through one of OpenImageIO's colour maps ("inferno",
// "magma", "viridis", ...: ImageBufAlgo::color_map), as RGB.
Image colorMapped(const Image& values, const std::string& map);

// SHA-1 of the float texel values and the image's shape (OpenImageIO's
// ImageBufAlgo::computePixelHashSHA1), independent of the file's metadata and compression.
std::string pixelHash(const Image& image);

}  // namespace pbrcheck
