// libFuzzer target: sweep files (check/sweep.h). parseSweep of the bytes; an accepted sweep must
// survive toJson -> parseSweep unchanged, and its first samples must be what the GPU kernel and the
// reference expect: finite, unit N, V and L, material values in [0, 1].
#include <algorithm>
#include <cmath>
#include <string>

#include "check/sweep.h"
#include "fuzz/fuzz_support.h"

namespace {

using namespace pbrcheck;

bool finite(const glm::vec4& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

bool unit(const glm::vec4& v) {
  return std::abs(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z) - 1.0f) < 1e-5f;
}

bool inUnitInterval(float x) { return x >= 0.0f && x <= 1.0f; }

void checkSample(const check::BrdfSample& s, int64_t index) {
  const glm::vec4* fields = &s.N;
  for (int i = 0; i < 8; ++i)
    if (!finite(fields[i]))
      fuzz::fail("sample " + std::to_string(index) + ": field " + std::to_string(i) +
                 " is not finite");
  if (!unit(s.N) || !unit(s.V) || !unit(s.L))
    fuzz::fail("sample " + std::to_string(index) + ": N, V or L is not a unit vector");
  const bool materials_ok =
      inUnitInterval(s.color_roughness.x) && inUnitInterval(s.color_roughness.y) &&
      inUnitInterval(s.color_roughness.z) && inUnitInterval(s.color_roughness.w) &&
      inUnitInterval(s.material.x) && inUnitInterval(s.material.y);
  if (!materials_ok)
    fuzz::fail("sample " + std::to_string(index) + ": a material value is outside [0, 1]");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::bytes(data, size);
  check::SweepSpec spec;
  if (!fuzz::acceptsOrInputError([&] { spec = check::parseSweep(text, "fuzz.json"); })) return 0;

  const std::string saved = check::toJson(spec);
  check::SweepSpec again;
  try {
    again = check::parseSweep(saved, "saved.json");
  } catch (const InputError& e) {
    fuzz::fail(std::string("toJson of an accepted sweep does not parse: ") + e.what() + "\n" +
               saved);
  }
  if (check::toJson(again) != saved)
    fuzz::fail("toJson -> parseSweep -> toJson changed the sweep:\n" + saved + "\n" +
               check::toJson(again));

  for (int64_t i = 0; i < std::min<int64_t>(spec.count, 16); ++i)
    checkSample(check::generateSample(spec, i), i);
  return 0;
}
