// The bounded reference of a block of configurations at once: in SIMD lanes where this CPU has
// them (check/reference_lanes.h: eight configurations in one pass of the reference with AVX-512,
// four with AVX2, bit for bit each configuration's GlslFloat evaluation), one configuration after
// another otherwise.
#pragma once

#include <glm/vec4.hpp>

#include <array>
#include <bitset>
#include <cstddef>
#include <string_view>
#include <vector>

#include "check/brdf_sample.h"
#include "check/brdf_terms.h"
#include "reference/brdf_model.h"
#include "reference/glsl_float.h"

namespace pbrcheck::check {

inline constexpr int kReferenceBlock = 64;  // configurations per block

// Where each row's values lie among one configuration's: row t's components from first[t].
struct BlockValueLayout {
  std::vector<size_t> first;
  size_t per_configuration = 0;
  explicit BlockValueLayout(const BrdfTermLayout& layout);
};

// Which rows each configuration of a block needs evaluated: needs[j][t] for row t of
// configuration j (none for a singular configuration, check/robustness.h).
inline constexpr size_t kMaxBlockRows = 32;
using BlockNeeds = std::array<std::bitset<kMaxBlockRows>, kReferenceBlock>;

// The reference values of the rows each configuration s[j] (with its GPU record record[j], j < n
// <= kReferenceBlock) needs, into values[j * per_configuration + first[t] + k]. In lanes, a row
// any configuration of a pass needs is evaluated for all of its lanes; one at a time, only where
// needed.
void referenceBlock(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                    const BrdfTermLayout& layout, const ref::BrdfModel& model,
                    const BlockNeeds& needs, const BlockValueLayout& where, ref::GlslFloat* values);

// How referenceBlock evaluates: one configuration at a time, or in the lanes of an instruction
// set. The fastest this CPU (and the build) has is the default, or the one the environment variable
// PBRCHECK_REFERENCE_ISA names (scalar, avx2, avx512; another is an InputError at the first use);
// tests and benchmarks that compare them set another (setReferenceIsa returns the previous one).
enum class ReferenceIsa { kScalar, kAvx2, kAvx512 };
std::string_view name(ReferenceIsa isa);
std::vector<ReferenceIsa> availableReferenceIsas();  // kScalar first
ReferenceIsa referenceIsa();
ReferenceIsa setReferenceIsa(ReferenceIsa isa);  // an unavailable one gives kScalar

namespace detail {
// The lanes' implementations (check/reference_lanes_*.cpp), where built.
using ReferenceBlockFn = void (*)(const BrdfSample* const*, const glm::vec4* const*, int,
                                  const BrdfTermLayout&, const ref::BrdfModel&, const BlockNeeds&,
                                  const BlockValueLayout&, ref::GlslFloat*);
void referenceBlockAvx2(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                        const BrdfTermLayout& layout, const ref::BrdfModel& model,
                        const BlockNeeds& needs, const BlockValueLayout& where,
                        ref::GlslFloat* values);
void referenceBlockAvx512(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                          const BrdfTermLayout& layout, const ref::BrdfModel& model,
                          const BlockNeeds& needs, const BlockValueLayout& where,
                          ref::GlslFloat* values);
}  // namespace detail

}  // namespace pbrcheck::check
