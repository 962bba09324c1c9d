// The bounded reference of a block of configurations at once: in SIMD lanes where this CPU has
// them (check/reference_lanes.cpp, AVX2: four configurations in one pass of the reference, bit for
// bit each configuration's GlslFloat evaluation), one configuration after another otherwise.
#pragma once

#include <glm/vec4.hpp>

#include <cstddef>
#include <vector>

#include "check/brdf_sample.h"
#include "check/brdf_terms.h"
#include "reference/brdf_model.h"
#include "reference/glsl_float.h"

namespace pbrcheck::check {

inline constexpr int kReferenceBlock = 4;  // configurations per block

// Where each row's values lie among one configuration's: row t's components from first[t].
struct BlockValueLayout {
  std::vector<size_t> first;
  size_t per_configuration = 0;
  explicit BlockValueLayout(const BrdfTermLayout& layout);
};

// The reference values of the rows t with `evaluate[t]` for configurations s[j] with GPU records
// record[j], j < n <= kReferenceBlock, into values[j * per_configuration + first[t] + k]; the
// configurations j with !regular[j] (singular: check/robustness.h) may be left out.
void referenceBlock(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                    const bool* regular, const BrdfTermLayout& layout, const ref::BrdfModel& model,
                    const std::vector<bool>& evaluate, const BlockValueLayout& where,
                    ref::GlslFloat* values);

// Whether referenceBlock runs in SIMD lanes on this machine, and a switch for tests and benchmarks
// that compare both ways (returns the previous setting; lanes only where the CPU has them).
bool referenceInLanes();
bool setReferenceInLanes(bool on);

namespace detail {
// The lanes' implementation (check/reference_lanes.cpp); false where it was not built.
bool referenceLanesBuilt();
void referenceBlockInLanes(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                           const BrdfTermLayout& layout, const ref::BrdfModel& model,
                           const std::vector<bool>& evaluate, const BlockValueLayout& where,
                           ref::GlslFloat* values);
}  // namespace detail

}  // namespace pbrcheck::check
