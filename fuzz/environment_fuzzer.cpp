// libFuzzer target: the environment loader's validation (ibl/environments.h over io/image_io.h).
//
// The first byte chooses the mode:
//   0 mod 4   validateTexels on an in-memory image built from the bytes: byte 1 the width, byte 2
//             the height (0 allowed), byte 3 the channels (1 + b % 4), byte 4 the flags
//             (require_finite, require_nonnegative), bytes 5-6 the limits, the rest the texels as
//             floats (repeated to fill the image);
//   otherwise loadEnvironment on the rest of the bytes written to a file named env.hdr, env.exr,
//             env.png or env.pfm (by the first byte / 4), which OpenImageIO reads, then the
//             environment's checks (2:1 or a 1:6 strip of cube faces, every texel finite and
//             non-negative) and the six-face resampling.
//
// Only the reader that the extension names is tried (OpenImageIO's try_all_readers is off): the
// other codecs OpenImageIO bundles are third-party code, fuzzed upstream, and each would make every
// input several times slower. The pixel limit is 2^16 instead of 2^28, so that a header claiming a
// huge image cannot exhaust the fuzzer's memory (the limit itself is what is being checked).
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <string>

#include "fuzz/fuzz_support.h"
#include "ibl/environments.h"
#include "io/image_io.h"

namespace {

using namespace pbrcheck;

constexpr const char* kExtensions[] = {".hdr", ".exr", ".png", ".pfm"};

void inMemory(const uint8_t* data, size_t size) {
  if (size < 7) return;
  Image image;
  image.width = data[1];
  image.height = data[2];
  image.channels = 1 + data[3] % 4;
  ImageReadOptions options;
  options.require_finite = (data[4] & 1) != 0;
  options.require_nonnegative = (data[4] & 2) != 0;
  options.max_pixels = 1 + data[5] * 256;
  options.max_dimension = 1 + data[6];
  image.pixels.resize(static_cast<size_t>(image.width) * image.height * image.channels);
  const size_t floats = (size - 7) / sizeof(float);
  for (size_t i = 0; floats > 0 && i < image.pixels.size(); ++i)
    std::memcpy(&image.pixels[i], data + 7 + (i % floats) * sizeof(float), sizeof(float));
  fuzz::acceptsOrInputError([&] { validateTexels(image, "fuzz", options); });
}

void fromFile(const uint8_t* data, size_t size) {
  const std::string name = std::string("env") + kExtensions[(data[0] / 4) % 4];
  const std::filesystem::path path = fuzz::scratchDir() / name;
  fuzz::writeFile(path, std::string_view(reinterpret_cast<const char*>(data + 1), size - 1));
  ImageReadOptions options;
  options.max_pixels = int64_t{1} << 16;
  Image env;
  if (!fuzz::acceptsOrInputError([&] { env = ibl::loadEnvironment(path.string(), options); }))
    return;
  // What the bake relies on: an equirect image of 2:1, three channels, finite and non-negative.
  if (env.width != 2 * env.height || env.channels != 3 ||
      env.pixels.size() != static_cast<size_t>(env.width) * env.height * 3)
    fuzz::fail("loadEnvironment returned a " + std::to_string(env.width) + " x " +
               std::to_string(env.height) + " x " + std::to_string(env.channels) + " image");
  for (float v : env.pixels)
    if (!std::isfinite(v) || v < 0) fuzz::fail("loadEnvironment returned a bad texel");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  OIIO::attribute("try_all_readers", 0);
  OIIO::attribute("threads", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  if (data[0] % 4 == 0)
    inMemory(data, size);
  else
    fromFile(data, size);
  return 0;
}
