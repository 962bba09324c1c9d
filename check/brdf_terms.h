// The rows of the BRDF stage: one entry per function of the BRDF contract, in one table. An entry
// names the function (the GLSL's and its reference twin's name, which the row takes), its
// components, the GLSL that stores its values in the kernel's record, and the reference that
// recomputes them. The kernel's record (check/kernels/brdf_terms.comp, storeTerms) is generated
// from the table and read back through it, so adding a row is one entry here, with the function
// in brdf/brdf.glsl, its twin in reference/ and its mutants in brdf/mutants.json
// (docs/ARCHITECTURE.md, "Add a term").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "check/brdf_sample.h"
#include "check/brdf_term_rows.h"
#include "reference/brdf_model.h"
#include "reference/glsl_float.h"
#include "reference/scene_vectors.h"

namespace pbrcheck::check {

// A declaration the BRDF file under test must (or, for an optional row, may) provide.
struct EntryPoint {
  std::string prototype;  // as documented: "float D_GGX(float NoH, float roughness)"
  std::string pattern;    // a regular expression that finds its definition
};

using GpuIntermediates = GpuIntermediatesOf<ref::GlslFloat>;
using BrdfTermInputs = TermInputsOf<ref::GlslFloat>;

struct BrdfTerm {
  std::string name;
  std::vector<std::string> components;  // at most 4 per vec4 slot of the record
  EntryPoint entry;                     // the function the row checks
  bool optional = false;                // a row only where the shader under test defines it
  bool brdf_domain = false;             // compared only where the GPU's NoL > 0
  // GLSL statements that store the components into `o[0..slots)` from `t` (TermInputs in
  // check/kernels/brdf_terms.comp: s, mat, sv, f0, light, distance, attenuation, lightIn).
  std::string glsl;
  // The reference values of the components, in order (rowReference of check/brdf_term_rows.h,
  // by the row's name); `gpu` holds the GPU's own values of the row's components, for a row whose
  // later components take an earlier one as input.
  std::function<void(const BrdfTermInputs&, const float* gpu, ref::GlslFloat* values)> reference;
  // Whether `reference` reads `gpu`: otherwise its values depend on the inputs alone, which lets a
  // mutant that changes only this row's values reuse them (check/brdf_reference_cache.h).
  bool reads_own_values = false;
  // The GPU's intermediates (BrdfTermInputs::gpu: the rows computeSceneVectors, computeF0 and
  // pointLightAttenuation) that `reference`, or the row's domain, reads. All three unless a row
  // declares less: a mutant that changes only the others then reuses the row's reference values.
  struct Reads {
    bool vectors = true, f0 = true, light = true;
  } reads;

  int slots() const { return static_cast<int>((components.size() + 3) / 4); }
};

// Every row, in the kernel's order.
const std::vector<BrdfTerm>& brdfTerms();

// The declarations every BRDF file must provide: the structs and the required rows' functions.
const std::vector<EntryPoint>& brdfEntryPoints();

// The rows a kernel built from `source` (includes resolved) evaluates, with each row's first slot
// in the record: the required rows and the optional rows `source` defines.
struct BrdfTermLayout {
  std::vector<const BrdfTerm*> terms;
  std::vector<int> first_slot;
  int slots = 0;  // vec4s per configuration
  // First slots of the rows the GPU's intermediates are read from (GpuIntermediates).
  int vectors_slot = 0, f0_slot = 0, light_slot = 0;
  IntermediateSlots intermediates() const { return {vectors_slot, f0_slot, light_slot}; }
  int index(const std::string& name) const;  // -1 where absent
};
BrdfTermLayout brdfTermLayout(const std::string& source);

// The GLSL of storeTerms for a layout (the kernel's include check/kernels/brdf_term_stores.glsl).
std::string termStoresGlsl(const BrdfTermLayout& layout);

// Names the declarations that `source` (includes resolved) lacks.
std::vector<std::string> missingEntryPoints(const std::string& source);

// The inputs of configuration `sample` and the GPU's `record` (layout.slots vec4s).
BrdfTermInputs termInputs(const BrdfSample& sample, const glm::vec4* record,
                          const BrdfTermLayout& layout, const ref::BrdfModel& model);

}  // namespace pbrcheck::check
