// The bounded reference (every row's value, fp32 bound and bias, and the statistics built from
// them) is bit for bit the one recorded below, over the default sweep: a change that makes the
// reference faster (vectorised, restructured) must not change a single bit of what `validate`
// decides from. A change that means to change the reference (a new bound, a new form) records
// the new digests, and says why in its commit.
//
// The GPU's records are synthetic and the same on every machine: each row's value is the
// reference's own rounded to float and then moved 0, 1 or 2 ULP by the configuration's index, so
// that the statistics see errors of both signs; the intermediates are the reference's own
// (rounded), as a GPU's would be.
#include <gtest/gtest.h>

#include <bitset>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "check/brdf_check.h"
#include "check/brdf_reference_cache.h"
#include "check/reference_block.h"
#include "check/robustness.h"
#include "check/sweep.h"
#include "reports/row_json.h"
#include "support/brdf_layout.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

// FNV-1a, 64 bits.
struct Digest {
  uint64_t h = 0xcbf29ce484222325ull;
  void add(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 0x100000001b3ull;
  }
  void add(const std::string& s) { add(s.data(), s.size()); }
};

float nudged(double value, int64_t i, size_t k) {
  float f = static_cast<float>(value);
  const int steps = static_cast<int>((i * 7 + static_cast<int64_t>(k) * 3) % 5) - 2;  // -2 ... 2
  for (int s = 0; s < std::abs(steps); ++s) f = std::nextafter(f, steps > 0 ? INFINITY : -INFINITY);
  return f;
}

// Every row's slots from the reference's values: three passes, so that the rows that read an
// intermediate (or their own values) read the ones the earlier passes stored.
std::vector<glm::vec4> syntheticRecords(const std::vector<BrdfSample>& samples,
                                        const BrdfTermLayout& layout, const ref::BrdfModel& model) {
  const auto slots = static_cast<size_t>(layout.slots);
  std::vector<glm::vec4> records(samples.size() * slots, glm::vec4(0.0f));
  for (size_t i = 0; i < samples.size(); ++i) {
    glm::vec4* record = &records[i * slots];
    if (singularityOf(samples[i], model) != Singularity::kNone) continue;
    for (int pass = 0; pass < 3; ++pass) {
      const BrdfTermInputs in = termInputs(samples[i], record, layout, model);
      for (size_t t = 0; t < layout.terms.size(); ++t) {
        const size_t n = layout.terms[t]->components.size();
        glm::vec4* own = record + layout.first_slot[t];
        float gpu[16];
        for (size_t k = 0; k < n; ++k) gpu[k] = own[k / 4][k % 4];
        G values[16];
        layout.terms[t]->reference(in, gpu, values);
        const bool intermediate = t == static_cast<size_t>(layout.index("computeSceneVectors")) ||
                                  t == static_cast<size_t>(layout.index("computeF0")) ||
                                  t == static_cast<size_t>(layout.index("pointLightAttenuation"));
        for (size_t k = 0; k < n; ++k)
          own[k / 4][k % 4] = intermediate ? static_cast<float>(values[k].value)
                                           : nudged(values[k].value, static_cast<int64_t>(i), k);
      }
    }
  }
  return records;
}

// The digest of every compared row's reference values and of every finished row, for `count`
// configurations of the default sweep under `model`.
uint64_t referenceDigest(const ref::BrdfModel& model, int64_t count) {
  const BrdfTermLayout layout = test::shippedBrdfLayout();
  const auto samples = generateSamples(defaultSweep(), 0, count);
  const auto records = syntheticRecords(samples, layout, model);
  BrdfReferenceCache cache(layout, {0, count});
  BrdfComparer comparer(layout, model, {}, {&cache, nullptr, {}});
  comparer.add(0, samples, records);
  Digest d;
  for (int64_t i = 0; i < count; ++i)
    for (size_t t = 0; t < layout.terms.size(); ++t) {
      const bool compared = cache.compared(i, t);
      d.add(&compared, sizeof compared);
      if (compared) d.add(cache.values(i, t), layout.terms[t]->components.size() * sizeof(G));
    }
  for (auto& stats : comparer.finish()) d.add(reports::toJson(Row{"", stats, "", ""}).dump());
  return d.h;
}

// The digest of the shipped model's first 20,000 configurations.
constexpr const char* kShipped20000 = "268e926bb703a6fb";

// Filament's choices: the height-correlated visibility, Burley on alpha, KHR's range window and
// the f90 of Lagarde.
ref::BrdfModel filamentModel() {
  ref::BrdfModel model;
  model.geometry = ref::GeometryModel::kSmithGgxHeightCorrelated;
  model.diffuse = ref::DiffuseModel::kBurleyAlpha;
  model.falloff = ref::LightFalloff::kKhrRange;
  model.f90 = ref::GrazingReflectance::kFilament;
  return model;
}

std::string hex(uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Every row's values in SIMD lanes are the one-configuration reference's, bit for bit; the first
// that are not are named. For every instruction set this CPU has (none but the scalar: nothing
// to compare, said).
int lanesMismatches(ReferenceIsa isa, const ref::BrdfModel& model, int64_t count) {
  const BrdfTermLayout layout = test::shippedBrdfLayout();
  const auto samples = generateSamples(defaultSweep(), 0, count);
  const auto records = syntheticRecords(samples, layout, model);
  const BlockValueLayout where(layout);
  std::bitset<kMaxBlockRows> all;
  for (size_t t = 0; t < layout.terms.size(); ++t) all.set(t);
  const auto slots = static_cast<size_t>(layout.slots);
  int mismatches = 0;
  for (int64_t first = 0; first < count; first += kReferenceBlock) {
    const int n = static_cast<int>(std::min<int64_t>(kReferenceBlock, count - first));
    const BrdfSample* s[kReferenceBlock];
    const glm::vec4* r[kReferenceBlock];
    bool regular[kReferenceBlock];
    BlockNeeds needs{};
    for (int j = 0; j < n; ++j) {
      s[j] = &samples[static_cast<size_t>(first + j)];
      r[j] = &records[static_cast<size_t>(first + j) * slots];
      regular[j] = singularityOf(*s[j], model) == Singularity::kNone;
      if (regular[j]) needs[static_cast<size_t>(j)] = all;
    }
    std::vector<G> lanes(kReferenceBlock * where.per_configuration);
    std::vector<G> scalar(lanes.size());
    const ReferenceIsa had = setReferenceIsa(isa);
    referenceBlock(s, r, n, layout, model, needs, where, lanes.data());
    setReferenceIsa(ReferenceIsa::kScalar);
    referenceBlock(s, r, n, layout, model, needs, where, scalar.data());
    setReferenceIsa(had);
    for (int j = 0; j < n; ++j) {
      if (!regular[j]) continue;
      for (size_t t = 0; t < layout.terms.size(); ++t)
        for (size_t k = 0; k < layout.terms[t]->components.size(); ++k) {
          const size_t at = static_cast<size_t>(j) * where.per_configuration + where.first[t] + k;
          if (std::memcmp(&lanes[at], &scalar[at], sizeof(G)) == 0) continue;
          if (++mismatches <= 5)
            ADD_FAILURE() << name(isa) << ": " << layout.terms[t]->name << "[" << k
                          << "] of configuration " << first + j << ": lanes " << lanes[at].value
                          << " +- " << lanes[at].bound << " (bias " << lanes[at].bias
                          << "), scalar " << scalar[at].value << " +- " << scalar[at].bound
                          << " (bias " << scalar[at].bias << ")";
        }
    }
  }
  return mismatches;
}

TEST(ReferenceLanes, EveryInstructionSetIsTheScalarReferenceBitForBit) {
  const auto isas = availableReferenceIsas();
  if (isas.size() == 1) GTEST_SKIP() << "this CPU (or build) has no SIMD lanes for the reference";
  const ref::BrdfModel filament = filamentModel();
  for (ReferenceIsa isa : isas) {
    if (isa == ReferenceIsa::kScalar) continue;
    EXPECT_EQ(lanesMismatches(isa, ref::BrdfModel{}, 20000), 0) << name(isa);
    EXPECT_EQ(lanesMismatches(isa, filament, 5000), 0) << name(isa) << ", Filament's model";
  }
}

// The recorded digests hold for every instruction set this CPU has (the default, the fastest, in
// the tests below).
TEST(ReferenceDigest, EveryInstructionSetGivesTheRecordedDigest) {
  for (ReferenceIsa isa : availableReferenceIsas()) {
    const ReferenceIsa had = setReferenceIsa(isa);
    EXPECT_EQ(hex(referenceDigest(ref::BrdfModel{}, 20000)), kShipped20000) << name(isa);
    setReferenceIsa(had);
  }
}

TEST(ReferenceDigest, TheShippedModelOverTheDefaultSweepIsTheRecordedOne) {
  EXPECT_EQ(hex(referenceDigest(ref::BrdfModel{}, defaultSweep().count)), "524ca9134889b958");
}

TEST(ReferenceDigest, FilamentsModelIsTheRecordedOne) {
  EXPECT_EQ(hex(referenceDigest(filamentModel(), 20000)), "d18b8aaf3847a566");
}

// LearnOpenGL's and Unreal's: the IBL remap of k, the Fresnel-weighted Lambert, the inverse square
// with a hard cutoff at the range, Unreal's f90.
TEST(ReferenceDigest, LearnOpenGlsModelIsTheRecordedOne) {
  ref::BrdfModel model;
  model.geometry = ref::GeometryModel::kSmithSchlickIbl;
  model.diffuse = ref::DiffuseModel::kLambertFresnelWeighted;
  model.falloff = ref::LightFalloff::kInverseSquare;
  model.f90 = ref::GrazingReflectance::kUnreal;
  model.light_cutoff = true;
  model.light_distance_floor = 0.0;
  EXPECT_EQ(hex(referenceDigest(model, 20000)), "5831c4a96e5024fd");
}

}  // namespace
}  // namespace pbrcheck::check
