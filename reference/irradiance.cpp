#include "reference/irradiance.h"

#include <cmath>

namespace pbrcheck::ref {

std::array<double, 9> shBasis(const glm::dvec3& d) {
  const double x = d.x, y = d.y, z = d.z;
  return {0.282094791773878,      // 1 / (2 sqrt(pi))
          0.488602511902920 * y,  // sqrt(3 / (4 pi))
          0.488602511902920 * z,
          0.488602511902920 * x,
          1.092548430592079 * x * y,  // sqrt(15 / (4 pi))
          1.092548430592079 * y * z,
          0.315391565252520 * (3.0 * z * z - 1.0),  // sqrt(5 / (16 pi))
          1.092548430592079 * x * z,
          0.546274215296040 * (x * x - y * y)};  // sqrt(15 / (16 pi))
}

std::array<glm::dvec3, 9> projectSH(const EnvTexels& env, const PyramidLayout& p, int level) {
  std::array<glm::dvec3, 9> L{};
  const int n = p.levelSize(level);
  for (int face = 0; face < kCubeFaces; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 w = cubeTexelDirection(face, i, j, n);
        const double omega = cubeTexelSolidAngle(i, j, n);
        const glm::vec4& t = env[static_cast<size_t>(p.index(level, face, i, j))];
        const auto Y = shBasis(w);
        for (int k = 0; k < 9; ++k) L[k] += glm::dvec3(t.x, t.y, t.z) * (Y[k] * omega);
      }
  return L;
}

glm::dvec3 shIrradiance(const std::array<glm::dvec3, 9>& L, const glm::dvec3& n) {
  static constexpr double A[9] = {kPi,     2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4,
                                  kPi / 4, kPi / 4,     kPi / 4,     kPi / 4};
  const auto Y = shBasis(n);
  glm::dvec3 E(0.0);
  for (int k = 0; k < 9; ++k) E += L[k] * (A[k] * Y[k]);
  return E;
}

}  // namespace pbrcheck::ref
