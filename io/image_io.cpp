#include "io/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "io/error.h"
#include "io/exr_header.h"
#include "io/files.h"
#include "io/image_channels.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

// OpenImageIO's messages can span lines (one per library that complained); ours are one line.
std::string oneLine(const std::string& text) {
  std::string line;
  std::istringstream lines(text);
  for (std::string part; std::getline(lines, part);) {
    const auto begin = part.find_first_not_of(" \t\r");
    if (begin == std::string::npos) continue;
    if (!line.empty()) line += "; ";
    line += part.substr(begin, part.find_last_not_of(" \t\r") + 1 - begin);
  }
  return line.empty() ? "unknown error" : line;
}

std::string sizeText(int64_t width, int64_t height) {
  return std::to_string(width) + " x " + std::to_string(height);
}

// An Image whose vector does not match its shape is a programming error, not a user's.
void requireShape(const Image& image) {
  if (image.width < 0 || image.height < 0 || image.channels < 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * image.channels)
    throw std::invalid_argument("Image of " + sizeText(image.width, image.height) + " x " +
                                std::to_string(image.channels) + " has " +
                                std::to_string(image.pixels.size()) + " values");
}

void checkSize(const std::string& name, int64_t width, int64_t height,
               const ImageReadOptions& options) {
  if (width < 0 || height < 0)
    throw InputError(name + ": invalid image size (" + sizeText(width, height) + ")");
  if (width == 0 || height == 0)
    throw InputError(name + ": zero-sized image (" + sizeText(width, height) + ")");
  if (width > options.max_dimension || height > options.max_dimension)
    throw InputError(name + ": image of " + sizeText(width, height) + " is too large (limit " +
                     std::to_string(options.max_dimension) + " pixels a side)");
  if (width * height > options.max_pixels)
    throw InputError(name + ": image of " + sizeText(width, height) + " is too large (limit " +
                     std::to_string(options.max_pixels) + " pixels)");
}

// "" for a good texel, else what is wrong with it.
std::string texelProblem(float v, const ImageReadOptions& options) {
  if (options.require_finite && std::isnan(v)) return "NaN";
  if (options.require_finite && std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  if (options.require_nonnegative && v < 0) {
    std::ostringstream s;
    s << "negative (" << v << ")";
    return s.str();
  }
  return "";
}

// OpenImageIO's own message for a file it cannot open ("Could not open file") omits why.
void requireReadable(const fs::path& path) {
  requireRegularFile(path);  // before open(): a FIFO blocks it, a device feeds the format probe
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path.string() + ": cannot read: " + std::strerror(errno));
  ::close(fd);
}

// Where a result channel comes from: a channel of the file, or a constant where it has none.
struct ChannelSource {
  int channel = -1;
  float constant = 0;
};

// `read` channels were read from the file (io/image_channels.h); its alpha is never taken for
// colour. An alpha-only file is read as grey.
std::vector<ChannelSource> channelSources(int read, int alpha, int wanted) {
  std::vector<int> colour;
  for (int c = 0; c < read; ++c)
    if (c != alpha) colour.push_back(c);
  if (colour.empty()) {
    colour.push_back(0);
    alpha = -1;
  }
  if (wanted == 1) return {{colour[0]}};
  std::vector<ChannelSource> sources;
  if (colour.size() == 1) {
    sources.assign(3, {colour[0]});
  } else {
    sources = {{colour[0]}, {colour[1]}, {colour.size() > 2 ? colour[2] : -1}};
  }
  if (wanted == 4) sources.push_back(alpha >= 0 ? ChannelSource{alpha} : ChannelSource{-1, 1});
  return sources;
}

Image convertChannels(std::vector<float> texels, int width, int height, int read,
                      const std::vector<ChannelSource>& sources) {
  Image image{width, height, static_cast<int>(sources.size())};
  bool identity = static_cast<int>(sources.size()) == read;
  for (int c = 0; c < image.channels; ++c) identity = identity && sources[c].channel == c;
  // The common case, a file with the channels asked for, needs no second copy of a large image.
  if (identity) {
    image.pixels = std::move(texels);
    return image;
  }
  image.pixels.resize(static_cast<size_t>(width) * height * sources.size());
  float* out = image.pixels.data();
  for (size_t i = 0; i < texels.size(); i += read)
    for (const ChannelSource& s : sources)
      *out++ = s.channel >= 0 ? texels[i + s.channel] : s.constant;
  return image;
}

// Encodes in memory, so that the file itself is written by writeFileAtomic. `texels` are of
// `type`, which OpenImageIO converts to the file's spec.format.
void writeEncoded(const fs::path& path, const char* format, const OIIO::ImageSpec& spec,
                  OIIO::TypeDesc type, const void* texels) {
  const std::string name = path.string();
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw InputError(name + ": cannot write: " + oneLine(OIIO::geterror()));
  OIIO::Filesystem::IOVecOutput memory;
  if (!out->set_ioproxy(&memory) || !out->open(name, spec) || !out->write_image(type, texels) ||
      !out->close())
    throw InputError(name + ": cannot write: " + oneLine(out->geterror()));
  const std::vector<unsigned char>& bytes = memory.buffer();
  writeFileAtomic(path,
                  std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::vector<std::string> exrChannelNames(const Image& image, const ExrWriteOptions& options) {
  if (!options.channel_names.empty()) {
    if (options.channel_names.size() != static_cast<size_t>(image.channels))
      throw std::invalid_argument("writeExr: " + std::to_string(options.channel_names.size()) +
                                  " channel names for " + std::to_string(image.channels) +
                                  " channels");
    return options.channel_names;
  }
  if (image.channels < 1 || image.channels > 4)
    throw std::invalid_argument("writeExr: name the channels of a " +
                                std::to_string(image.channels) + "-channel image");
  const std::vector<std::string> rgba = {"R", "G", "B", "A"};
  return {rgba.begin(), rgba.begin() + image.channels};
}

// OpenImageIO writes the EXR envmap attribute from its "textureformat" attribute.
std::string textureFormat(const Image& image, const std::string& envmap) {
  if (envmap == "latlong") return "LatLong Environment";
  if (envmap == "cube") {
    if (image.height != 6 * image.width)
      throw std::invalid_argument("writeExr: a cube map is W x 6W, not " +
                                  sizeText(image.width, image.height));
    return "CubeFace Environment";
  }
  throw std::invalid_argument("writeExr: unknown envmap \"" + envmap + "\"");
}

unsigned char toByte(float v) {
  if (!(v > 0)) return 0;  // NaN too
  if (v >= 1) return 255;
  return static_cast<unsigned char>(std::lround(v * 255.0f));
}

// An OpenEXR image whose data window (the pixels stored) is not its display window (the image):
// the data placed where it lies in the display window, black (and alpha 0) elsewhere, what lies
// outside the display window dropped. OpenImageIO reads the data window alone.
Image inDisplayWindow(const Image& data, const OIIO::ImageSpec& spec) {
  Image full = Image::zeros(spec.full_width, spec.full_height, data.channels);
  for (int y = 0; y < data.height; ++y) {
    const int fy = spec.y - spec.full_y + y;
    if (fy < 0 || fy >= full.height) continue;
    for (int x = 0; x < data.width; ++x) {
      const int fx = spec.x - spec.full_x + x;
      if (fx < 0 || fx >= full.width) continue;
      for (int c = 0; c < data.channels; ++c) full.at(fx, fy, c) = data.at(x, y, c);
    }
  }
  return full;
}

// A multi-part OpenEXR (or any file of several subimages) holds several images: which one is the
// input is not pbrcheck's to guess (issue 13). Leaves `in` at subimage 0.
void refuseMultiPart(OIIO::ImageInput& in, const std::string& name) {
  int parts = 0;
  std::string list;
  for (; parts < 1000 && in.seek_subimage(parts, 0); ++parts) {
    std::string part = in.spec().get_string_attribute("oiio:subimagename");
    if (part.empty()) part = std::string("#") + std::to_string(parts);
    if (parts < 8)
      list += (list.empty() ? "" : ", ") + part;
    else if (parts == 8)
      list += ", ...";
  }
  (void)in.geterror();  // the failed seek past the last part
  if (!in.seek_subimage(0, 0)) throw InputError(name + ": cannot read: " + oneLine(in.geterror()));
  if (parts > 1)
    throw InputError(name + ": a multi-part image (" + std::to_string(parts) + " parts: " + list +
                     "): pbrcheck reads one image; extract the part to use (e.g. oiiotool " + name +
                     " --subimage PART -o OUT.exr)");
}

// Channels [begin, end) of the current subimage as float. A scanline file of one format is read
// as stored (into a buffer of its size, then converted here, unless it is float already):
// OpenImageIO 2.4's conversion path allocates 64 MB whatever the image's size
// (ImageInput::read_scanlines sizes its chunk by 2^26 bytes over a scanline's), which made every
// small texture and fuzz input cost that.
bool readAsFloat(OIIO::ImageInput& in, int begin, int end, float* out) {
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.tile_width != 0 || !spec.channelformats.empty())
    return in.read_image(0, 0, begin, end, OIIO::TypeDesc::FLOAT, out);
  const auto readStored = [&](void* data) {
    return in.read_scanlines(0, 0, spec.y, spec.y + spec.height, 0, begin, end,
                             OIIO::TypeDesc::UNKNOWN, data);
  };
  if (spec.format == OIIO::TypeDesc::FLOAT) return readStored(out);
  const size_t values = static_cast<size_t>(spec.width) * spec.height * (end - begin);
  std::vector<std::byte> stored(values * spec.format.size());
  return readStored(stored.data()) &&
         OIIO::convert_pixel_values(spec.format, stored.data(), OIIO::TypeDesc::FLOAT, out,
                                    static_cast<int>(values));
}

// The channels `picked` of the current subimage, interleaved in that order: one read where they
// are the first ones, else one read a channel (no buffer for the channels not picked).
std::vector<float> readPicked(OIIO::ImageInput& in, const std::vector<int>& picked,
                              const std::string& name) {
  const OIIO::ImageSpec& spec = in.spec();
  const size_t pixels = static_cast<size_t>(spec.width) * spec.height, n = picked.size();
  std::vector<float> texels(pixels * n);
  bool leading = true;
  for (size_t c = 0; c < n; ++c) leading = leading && picked[c] == static_cast<int>(c);
  // Some readers (libjpeg's on a truncated file) fill the rest with grey, record the error and
  // report success.
  const auto read = [&](int begin, int end, float* out) {
    if (!readAsFloat(in, begin, end, out) || in.has_error())
      throw InputError(name + ": corrupt or truncated image: " + oneLine(in.geterror()));
  };
  if (leading) {
    read(0, static_cast<int>(n), texels.data());
    return texels;
  }
  std::vector<float> plane(pixels);
  for (size_t c = 0; c < n; ++c) {
    read(picked[c], picked[c] + 1, plane.data());
    for (size_t i = 0; i < pixels; ++i) texels[i * n + c] = plane[i];
  }
  return texels;
}

}  // namespace

Image readImage(const fs::path& path, const ImageReadOptions& options) {
  if (options.channels != 1 && options.channels != 3 && options.channels != 4)
    throw std::invalid_argument("readImage: channels must be 1, 3 or 4, not " +
                                std::to_string(options.channels));
  const std::string name = path.string();
  requireReadable(path);
  for (const ExrDeclaredSize& d : checkExrHeader(path))
    if (d.width > 0 && d.height > 0)
      checkSize(d.attribute == "dataWindow" ? name : name + " (its OpenEXR " + d.attribute + ")",
                d.width, d.height, options);
  // Keep PNG's unassociated alpha as stored: by default OpenImageIO premultiplies colour by it.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(name, &config);
  if (!in) throw InputError(name + ": cannot read: " + oneLine(OIIO::geterror()));
  refuseMultiPart(*in, name);
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth != 1)
    throw InputError(name + ": cannot read: a volume image (depth " + std::to_string(spec.depth) +
                     ")");
  checkSize(name, spec.width, spec.height, options);
  const bool cropped = spec.full_width > 0 && spec.full_height > 0 &&
                       (spec.x != spec.full_x || spec.y != spec.full_y ||
                        spec.width != spec.full_width || spec.height != spec.full_height);
  if (cropped)
    checkSize(name + " (its display window)", spec.full_width, spec.full_height, options);

  const ChannelChoice choice = chooseChannels(spec.channelnames, spec.alpha_channel, name);
  const int read = static_cast<int>(choice.picked.size());
  Image image = convertChannels(readPicked(*in, choice.picked, name), spec.width, spec.height, read,
                                channelSources(read, choice.alpha, options.channels));
  image.source_channels = choice.names;
  if (cropped) image = inDisplayWindow(image, spec);
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  const bool integer = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                       spec.format.basetype == OIIO::TypeDesc::UINT16;
  image.srgb_encoded =
      integer && (space.empty() || space == "sRGB" || space == "srgb_rec709_scene");
  validateTexels(image, name, options);
  return image;
}

double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double v) {
  return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

void validateTexels(const Image& image, const std::string& name, const ImageReadOptions& options) {
  requireShape(image);
  checkSize(name, image.width, image.height, options);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float v = image.pixels[i];
    if (std::isfinite(v) && v >= 0) continue;
    const std::string problem = texelProblem(v, options);
    if (problem.empty()) continue;
    const size_t texel = i / image.channels;
    throw InputError(name + ": texel (" + std::to_string(texel % image.width) + ", " +
                     std::to_string(texel / image.width) + ") channel " +
                     std::to_string(i % image.channels) + " is " + problem);
  }
}

void writeExr(const fs::path& path, const Image& image, const ExrWriteOptions& options) {
  requireShape(image);
  OIIO::ImageSpec spec(image.width, image.height, image.channels,
                       options.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.channelnames = exrChannelNames(image, options);
  const auto alpha = std::find(spec.channelnames.begin(), spec.channelnames.end(), "A");
  spec.alpha_channel =
      alpha == spec.channelnames.end() ? -1 : static_cast<int>(alpha - spec.channelnames.begin());
  for (const auto& [key, value] : options.attributes) spec.attribute(key, value);
  // After the caller's attributes, which could otherwise change them.
  spec.attribute("compression", "zip");
  // No time of writing (OpenImageIO adds the current DateTime unless it is set, and leaves an
  // empty one out): the same image gives the same bytes on every run.
  spec.attribute("DateTime", "");
  if (!options.envmap.empty())
    spec.attribute("textureformat", textureFormat(image, options.envmap));
  writeEncoded(path, "openexr", spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
}

void writePng(const fs::path& path, const Image& image) {
  requireShape(image);
  std::vector<unsigned char> bytes(image.pixels.size());
  std::transform(image.pixels.begin(), image.pixels.end(), bytes.begin(), toByte);
  OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
  // Otherwise OpenImageIO takes the colour as premultiplied and divides it by alpha.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  writeEncoded(path, "png", spec, OIIO::TypeDesc::UINT8, bytes.data());
}

std::string pixelHash(const Image& image) {
  requireShape(image);
  const OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
  // The ImageBuf only reads through the pointer.
  const OIIO::ImageBuf buffer(spec, const_cast<float*>(image.pixels.data()));
  // The shape is hashed too: the same values as 2 x 1 and as 1 x 2 are different images.
  return OIIO::ImageBufAlgo::computePixelHashSHA1(
      buffer, sizeText(image.width, image.height) + " x " + std::to_string(image.channels));
}

Image colorMapped(const Image& values, const std::string& map) {
  OIIO::ImageBuf src(OIIO::ImageSpec(values.width, values.height, 1, OIIO::TypeDesc::FLOAT),
                     const_cast<float*>(values.pixels.data()));
  const OIIO::ImageBuf mapped = OIIO::ImageBufAlgo::color_map(src, 0, map);
  Image out;
  out.width = values.width;
  out.height = values.height;
  out.channels = 3;
  out.pixels.resize(static_cast<size_t>(out.width) * out.height * 3);
  mapped.get_pixels(OIIO::ROI(0, out.width, 0, out.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                    out.pixels.data());
  return out;
}

}  // namespace pbrcheck
