#include "reference/environment_integrals.h"

#include <tbb/parallel_for.h>
#include <boost/math/quadrature/gauss.hpp>
#include <glm/geometric.hpp>

#include <cmath>

#include "reference/constants.h"
#include "reference/ggx.h"
#include "reference/smith.h"

namespace pbrcheck::ref {
namespace {

// Sum over the pixels of f(pixel index), parallel and deterministic: fixed blocks, in order.
template <class F>
glm::dvec4 sumPixels(const EquirectPixels& env, F f) {
  const size_t n = env.direction.size();
  constexpr size_t kBlock = 4096;
  const size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<glm::dvec4> partial(blocks, glm::dvec4(0.0));
  tbb::parallel_for(size_t{0}, blocks, [&](size_t b) {
    glm::dvec4 s(0.0);
    for (size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) s += f(i);
    partial[b] = s;
  });
  glm::dvec4 total(0.0);
  for (const auto& p : partial) total += p;
  return total;
}

}  // namespace

EquirectPixels equirectPixels(int width, int height, const std::vector<float>& rgb) {
  EquirectPixels e;
  e.width = width;
  e.height = height;
  const size_t n = static_cast<size_t>(width) * height;
  e.direction.resize(n);
  e.solid_angle.resize(n);
  e.radiance.resize(n);
  for (int y = 0; y < height; ++y) {
    const double omega =
        (2.0 * kPi / width) * (std::cos(kPi * y / height) - std::cos(kPi * (y + 1) / height));
    const double theta = kPi * (y + 0.5) / height;
    for (int x = 0; x < width; ++x) {
      const double phi = ((x + 0.5) / width - 0.5) * 2.0 * kPi;
      const size_t i = static_cast<size_t>(y) * width + x;
      e.direction[i] = {std::sin(theta) * std::sin(phi), std::cos(theta),
                        -std::sin(theta) * std::cos(phi)};
      e.solid_angle[i] = omega;
      e.radiance[i] = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
    }
  }
  return e;
}

glm::dvec3 irradianceOverPiTruth(const EquirectPixels& env, const glm::dvec3& n) {
  const glm::dvec4 s = sumPixels(env, [&](size_t i) {
    const double c = glm::dot(n, env.direction[i]);
    return c > 0.0 ? glm::dvec4(env.radiance[i] * (c * env.solid_angle[i]), 0.0) : glm::dvec4(0.0);
  });
  return glm::dvec3(s) / kPi;
}

glm::dvec3 prefilteredTruth(const EquirectPixels& env, const glm::dvec3& N, double roughness,
                            const BrdfModel& model) {
  const glm::dvec4 s = sumPixels(env, [&](size_t i) {
    const glm::dvec3& l = env.direction[i];
    const double NoL = glm::dot(N, l);
    if (NoL <= 0.0) return glm::dvec4(0.0);
    const double NoH = std::sqrt(std::max(0.0, (1.0 + NoL) / 2.0));  // h = (N + l) / |N + l|
    const double w = NoL * D_GGX(NoH, roughness, model) * env.solid_angle[i];
    return glm::dvec4(env.radiance[i] * w, w);
  });
  return glm::dvec3(s) / s.w;
}

glm::dvec3 specularTruth(const EquirectPixels& env, const glm::dvec3& N, const glm::dvec3& V,
                         double roughness, DfgGeometry geometry, const BrdfModel& model) {
  const double NoV = std::max(glm::dot(N, V), model.min_NoV);
  const glm::dvec4 s = sumPixels(env, [&](size_t i) {
    const glm::dvec3& l = env.direction[i];
    const double NoL = glm::dot(N, l);
    if (NoL <= 0.0) return glm::dvec4(0.0);
    const glm::dvec3 h = glm::normalize(l + V);
    const double NoH = std::max(glm::dot(N, h), 0.0);
    const double G = G_SmithIBL(NoV, NoL, roughness, geometry, model);
    const double f = D_GGX(NoH, roughness, model) * G / (4.0 * NoL * NoV);
    return glm::dvec4(env.radiance[i] * (f * NoL * env.solid_angle[i]), 0.0);
  });
  return glm::dvec3(s);
}

glm::dvec2 dfgQuadrature(double NoV, double roughness, DfgGeometry geometry, const BrdfModel& model,
                         int panels) {
  using Gauss = boost::math::quadrature::gauss<double, 16>;
  const double alpha = roughness * roughness, a2 = alpha * alpha;
  const double sin_v = std::sqrt(std::max(0.0, 1.0 - NoV * NoV));
  auto composite = [&](auto f, double a, double b, int p) {
    double sum = 0.0;
    const double h = (b - a) / p;
    for (int k = 0; k < p; ++k) sum += Gauss::integrate(f, a + k * h, a + (k + 1) * h);
    return sum;
  };
  // A and B over (w, phi), u = 1 - w^2, with density 1 / (2 pi) in phi; see white_furnace_test.
  auto channel = [&](bool b_channel) {
    return composite(
        [&](double w) {
          const double u = 1.0 - w * w;
          const double cos2 = a2 == 0.0 ? 1.0 : (1.0 - u) / (1.0 + (a2 - 1.0) * u);
          const double cos_h = std::sqrt(cos2), sin_h = std::sqrt(std::max(0.0, 1.0 - cos2));
          const double s = sin_v * sin_h;
          double c = -1.0;
          if (s > 0.0) {
            c = std::max(NoV * (1.0 - 2.0 * cos2) / (2.0 * s * cos_h), -NoV * cos_h / s);
          } else if (NoV * (2.0 * cos2 - 1.0) <= 0.0) {
            return 0.0;
          }
          if (c >= 1.0) return 0.0;
          const double phi_max = std::acos(std::max(c, -1.0));
          return 2.0 * w *
                 composite(
                     [&](double phi) {
                       const double VoH = sin_v * sin_h * std::cos(phi) + NoV * cos_h;
                       const double NoL = 2.0 * VoH * cos_h - NoV;
                       if (NoL <= 0.0 || VoH <= 0.0) return 0.0;
                       const double G = G_SmithIBL(NoV, NoL, roughness, geometry, model);
                       const double Gvis = G * VoH / (cos_h * NoV);
                       const double Fc = std::pow(1.0 - VoH, 5.0);
                       return (b_channel ? Fc : 1.0 - Fc) * Gvis;
                     },
                     0.0, phi_max, panels) /
                 kPi;
        },
        0.0, 1.0, 2 * panels);
  };
  return {channel(false), channel(true)};
}

glm::dvec2 dfgKarisMobileFit(double NoV, double roughness) {
  const double c0[4] = {-1.0, -0.0275, -0.572, 0.022}, c1[4] = {1.0, 0.0425, 1.04, -0.04};
  double r[4];
  for (int k = 0; k < 4; ++k) r[k] = roughness * c0[k] + c1[k];
  const double a004 = std::min(r[0] * r[0], std::exp2(-9.28 * NoV)) * r[0] + r[1];
  return {-1.04 * a004 + r[2], 1.04 * a004 + r[3]};
}

}  // namespace pbrcheck::ref
