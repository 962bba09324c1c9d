// What the IBL rows share (check/ibl_check.cpp, check/ibl_lookups.cpp): a row accumulated in
// parallel and in order, and the RGB components of a texel or a lookup.
#pragma once

#include <glm/vec4.hpp>

#include <string>
#include <vector>

#include "check/term_stats.h"
#include "reference/glsl_math.h"

namespace pbrcheck::check::ibl_rows {

using G = ref::GlslFloat;
using ref::Vec3;

// A row of `count` values added by add(k, acc) in parallel chunks, merged in order.
template <class F>
inline TermAccumulator accumulate(const std::string& term,
                                  const std::vector<std::string>& components, int64_t count,
                                  F&& add) {
  TermAccumulator total(term, components);
  accumulateInOrder(total, count, 64, add);
  return total;
}

inline void addRgb(TermAccumulator& acc, int64_t key, const glm::vec4& gpu, const G* ref) {
  acc.add(key, 0, gpu.x, ref[0]);
  acc.add(key, 1, gpu.y, ref[1]);
  acc.add(key, 2, gpu.z, ref[2]);
}

inline void addRgb(TermAccumulator& acc, int64_t key, const glm::vec4& gpu, const Vec3<G>& ref) {
  acc.add(key, 0, gpu.x, ref.x);
  acc.add(key, 1, gpu.y, ref.y);
  acc.add(key, 2, gpu.z, ref.z);
}

inline const std::vector<std::string> kRgb = {"r", "g", "b"};

}  // namespace pbrcheck::check::ibl_rows
