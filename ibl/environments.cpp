#include "ibl/environments.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <tuple>

#include <tbb/parallel_for.h>

#include "io/error.h"
#include "reference/cube_sampling.h"
#include "reference/cubemap.h"
#include "util/memo.h"

namespace pbrcheck::ibl {
namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 fromSpherical(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kPi / 180.0, el = elevation_deg * kPi / 180.0;
  return {std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az)};
}

glm::dvec3 sky(const glm::dvec3& d) {
  static const glm::dvec3 sun = fromSpherical(45.0, 35.0);
  constexpr double kSunRadius = 0.265 * kPi / 180.0;  // 0.53 degrees across, like the sun
  const double elevation = d.y;
  glm::dvec3 L;
  if (elevation >= 0.0) {
    const double t = std::sqrt(elevation);
    L = glm::mix(glm::dvec3(1.0, 0.95, 0.9), glm::dvec3(0.25, 0.45, 1.0), t) * 1.2;
  } else {
    L = glm::dvec3(0.35, 0.3, 0.25) * (0.4 + 0.1 * std::exp(4.0 * elevation));
  }
  const double angle = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
  if (angle < kSunRadius) L += glm::dvec3(1.0, 0.96, 0.9) * 1.2e5;
  L += glm::dvec3(1.0, 0.9, 0.7) * (2.0 * std::exp(-angle / 0.05));  // a glow around it
  return L;
}

// A softbox: radiance inside an angular rectangle of (azimuth, elevation).
struct Softbox {
  double azimuth, elevation, half_width, half_height;  // degrees
  glm::dvec3 radiance;
};

glm::dvec3 studio(const glm::dvec3& d) {
  static const Softbox boxes[] = {
      {-40.0, 30.0, 18.0, 14.0, glm::dvec3(30.0, 29.0, 27.0)},    // key
      {60.0, 15.0, 25.0, 20.0, glm::dvec3(10.0, 10.0, 11.0)},     // fill
      {170.0, 20.0, 3.0, 30.0, glm::dvec3(300.0, 300.0, 310.0)},  // rim strip
      {0.0, 85.0, 40.0, 4.0, glm::dvec3(60.0, 60.0, 60.0)},       // top
  };
  const double elevation = std::asin(std::clamp(d.y, -1.0, 1.0)) * 180.0 / kPi;
  const double azimuth = std::atan2(d.x, -d.z) * 180.0 / kPi;
  glm::dvec3 L(0.02, 0.02, 0.022);
  if (d.y < 0.0) L = glm::dvec3(0.05, 0.045, 0.04);  // the floor
  for (const auto& b : boxes) {
    double da = std::remainder(azimuth - b.azimuth, 360.0);
    if (b.elevation + b.half_height > 90.0) da = 0.0;  // near the zenith: elevation alone
    if (std::abs(da) < b.half_width && std::abs(elevation - b.elevation) < b.half_height)
      L = b.radiance;
  }
  return L;
}

glm::dvec3 gradient(const glm::dvec3& d) {
  return glm::dvec3(1.0, 0.8, 0.6) * (0.5 + 0.5 * d.y) +
         glm::dvec3(0.2, 0.5, 1.0) * (0.3 * (0.5 + 0.5 * d.x)) +
         glm::dvec3(0.3, 0.1, 0.2) * (0.2 * (0.5 - 0.5 * d.z));
}

// The direction of equirect coordinates (u, v) (ibl/cubemap.glsl): u = 0.5 + atan(x, -z) / 2 pi,
// v = acos(y) / pi.
glm::dvec3 equirectDirection(double u, double v) {
  const double phi = (u - 0.5) * 2.0 * kPi, theta = v * kPi;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

Image sixFaceToEquirect(const Image& strip, const std::string& name) {
  const int n = strip.width;
  ref::EnvTexels env;
  ref::PyramidLayout layout{n, 1, 0};
  env.assign(static_cast<size_t>(layout.texelCount()), glm::vec4(0.0f));
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        env[static_cast<size_t>(layout.index(0, f, i, j))] = {
            strip.at(i, f * n + j, 0), strip.at(i, f * n + j, 1), strip.at(i, f * n + j, 2), 1.0f};
  ref::fillCubeBorders(env, layout, 0);
  Image out;
  out.width = 4 * n;
  out.height = 2 * n;
  out.channels = 3;
  out.pixels.resize(static_cast<size_t>(out.width) * out.height * 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const glm::dvec3 d = equirectDirection((x + 0.5) / out.width, (y + 0.5) / out.height);
      const auto L = ref::pyramidSampleLevel<double>(env, layout, {d.x, d.y, d.z}, 0);
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = static_cast<float>(L[c]);
    }
  validateTexels(out, name, {});
  return out;
}

}  // namespace

const std::vector<std::string>& builtinEnvironmentNames() {
  static const std::vector<std::string> names = {"white", "sky", "studio", "gradient"};
  return names;
}

bool isBuiltinEnvironment(const std::string& name) {
  for (const auto& n : builtinEnvironmentNames())
    if (n == name) return true;
  return false;
}

glm::dvec3 builtinRadiance(const std::string& name, const glm::dvec3& d) {
  if (name == "white") return glm::dvec3(1.0);
  if (name == "sky") return sky(d);
  if (name == "studio") return studio(d);
  return gradient(d);
}

namespace {

Image generateBuiltin(const std::string& name, int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.channels = 3;
  img.pixels.resize(static_cast<size_t>(width) * height * 3);
  constexpr int kSub = 4;
  // Rows in parallel: each texel is its own, so the image does not depend on the thread count.
  tbb::parallel_for(0, height, [&](int y) {
    const double c0 = std::cos(kPi * y / height), c1 = std::cos(kPi * (y + 1) / height);
    for (int x = 0; x < width; ++x) {
      glm::dvec3 sum(0.0);
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const double u = (x + (sx + 0.5) / kSub) / width;
          const double cos_theta = c0 + (c1 - c0) * (sy + 0.5) / kSub;  // equal solid angle
          const double v = std::acos(cos_theta) / kPi;
          sum += builtinRadiance(name, equirectDirection(u, v));
        }
      sum /= kSub * kSub;
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(sum[c]);
    }
  });
  return img;
}

}  // namespace

Image builtinEnvironment(const std::string& name, int width, int height) {
  // Every Renderer and bake of a run asks for the same few: each generated once (util/memo.h).
  static util::Memo<std::tuple<std::string, int, int>, Image> memo;
  return *memo.get({name, width, height}, [&] { return generateBuiltin(name, width, height); });
}

Image loadEnvironment(const std::string& spec, const ImageReadOptions& options) {
  const std::string prefix = "builtin:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::string name = spec.substr(prefix.size());
    if (!isBuiltinEnvironment(name)) {
      std::string list;
      for (const auto& n : builtinEnvironmentNames()) list += (list.empty() ? "" : ", ") + n;
      throw InputError(spec + ": no such built-in environment (built-ins: " + list + ")");
    }
    return builtinEnvironment(name);
  }
  ImageReadOptions rgb = options;
  rgb.channels = 3;
  // 8192 x 4096, or a six-face strip of 1024 x 6144: refused from the header, before a 16K image
  // takes 4 GB to decode (the bake resamples to at most 4096^2 faces at 1/4 of that anyway).
  rgb.max_pixels = std::min<int64_t>(rgb.max_pixels, int64_t{8192} * 4096);
  Image img = readImage(spec, rgb);
  // An 8- or 16-bit PNG or JPEG holds sRGB-encoded values: decoded to the radiance they stand for
  // (grey 128 is 0.216, not 0.502). HDR and EXR texels are linear already.
  if (img.srgb_encoded) {
    for (float& v : img.pixels) v = static_cast<float>(srgbToLinear(v));
    img.srgb_encoded = false;
  }
  if (img.height == 6 * img.width) {
    Image equirect = sixFaceToEquirect(img, spec);
    equirect.source_channels = img.source_channels;
    return equirect;
  }
  if (img.width != 2 * img.height)
    throw InputError(spec +
                     ": an environment is an equirectangular image of aspect 2:1 or a "
                     "six-face strip of aspect 1:6, not " +
                     std::to_string(img.width) + " x " + std::to_string(img.height));
  return img;
}

}  // namespace pbrcheck::ibl
