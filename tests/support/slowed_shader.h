// The deliberately slowed shader of the bench tests: ibl/pixel_color.glsl with a loop of
// `iterations` transcendental steps a pixel, whose result is kept (scaled to nothing) so that the
// compiler cannot drop it. 500 steps cost several times the frame on llvmpipe.
#pragma once

#include <filesystem>
#include <string>

#include "tests/support/run_command.h"

namespace pbrcheck::test {

inline std::string slowedPixelColor(int iterations) {
  std::string text = slurp(std::filesystem::path(PBRCHECK_SOURCE_DIR) / "ibl/pixel_color.glsl");
  const std::string at = "  c.color = combineLighting(c.direct, c.ibl, mat);";
  const size_t where = text.find(at);
  if (where == std::string::npos) return "#error ibl/pixel_color.glsl changed: see slowed_shader.h";
  text.replace(where, at.size(),
               at + "\n  vec3 slow = P;\n  for (int i = 0; i < " + std::to_string(iterations) +
                   "; ++i) slow = sin(slow * 1.7 + vec3(float(i)));\n"
                   "  c.color.rgb += slow * 1e-20;");
  return text;
}

}  // namespace pbrcheck::test
