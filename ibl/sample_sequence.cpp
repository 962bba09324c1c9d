#include "ibl/sample_sequence.h"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace pbrcheck::ibl {

std::vector<glm::vec4> hammersleySequence(int count) {
  std::vector<glm::vec4> out(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    uint32_t bits = static_cast<uint32_t>(i);  // radical inverse: the bits of i mirrored
    bits = (bits << 16) | (bits >> 16);
    bits = ((bits & 0x00ff00ffu) << 8) | ((bits & 0xff00ff00u) >> 8);
    bits = ((bits & 0x0f0f0f0fu) << 4) | ((bits & 0xf0f0f0f0u) >> 4);
    bits = ((bits & 0x33333333u) << 2) | ((bits & 0xccccccccu) >> 2);
    bits = ((bits & 0x55555555u) << 1) | ((bits & 0xaaaaaaaau) >> 1);
    const double u = static_cast<double>(i) / count;
    const double v = bits * 0x1p-32;
    const double phi = 2.0 * std::numbers::pi * v;
    out[static_cast<size_t>(i)] = {static_cast<float>(u), static_cast<float>(std::cos(phi)),
                                   static_cast<float>(std::sin(phi)), static_cast<float>(v)};
  }
  return out;
}

}  // namespace pbrcheck::ibl
