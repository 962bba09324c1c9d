// Known approximations of the model (docs/BRING_YOUR_OWN_SHADER.md, "Approximations"): a mapping
// may declare that a term of the shader is a published approximation of the model's (Fresnel by
// the spherical-Gaussian exp2 fit, the correlated visibility by Hammon's fit, roughness stored in
// 8 bits). The term's rows are then accuracy measurements, not equivalence rows: the largest
// error of the shader's values against the exact model, where it occurs, against the threshold
// the user gives. Every other row is still an equivalence row, evaluated around the shader's own
// values of the approximated terms (ref::TermDeviations), so that a lobe built on an approximate
// Fresnel is checked exactly on it.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "check/brdf_terms.h"
#include "check/stage.h"
#include "check/term_stats.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

struct Approximation {
  std::string term;  // the mapping's key: "D", "G", "V", "F", "specular", "diffuse", "attenuation"
  bool relative =
      false;  // the error is |shader - model| / max(|model|, 1e-6), else |shader - model|
  double threshold = 0.0;
  std::string about;  // what it is, as the user names it
};

// The mapping keys a term may be declared an approximation for.
const std::vector<std::string>& approximableTerms();

// The contract rows whose values the term's approximation changes: "V" -> V_Smith and G_Smith
// (the glue derives one from the other), "attenuation" -> pointLightAttenuation, ...
std::vector<std::string> rowsOf(const Approximation& a);

nlohmann::json toJson(const std::vector<Approximation>& approximations);

// The approximated rows of a kernel's layout, and how each sets the deviations.
class ApproximatedRows {
 public:
  ApproximatedRows() = default;
  ApproximatedRows(const BrdfTermLayout& layout, const std::vector<Approximation>& approximations);
  bool empty() const { return of_.empty() || count_ == 0; }
  // The approximation row t of the layout measures, or null for an equivalence row.
  const Approximation* of(size_t t) const { return t < of_.size() ? of_[t] : nullptr; }
  // Sets the deviations from row t's GPU values and the model's (ref), on the GPU's inputs.
  void setDeviation(size_t t, const float* gpu, const ref::GlslFloat* ref,
                    ref::TermDeviations& deviations) const;
  // Where the shader's G is approximated and it has no V row of its own: V's deviation from G's,
  // V = G / (4 NoL NoV) at the GPU's cosines.
  void finish(const GpuIntermediates& gpu, ref::TermDeviations& deviations) const;

 private:
  std::vector<const Approximation*> of_;  // per layout row
  // Per layout row, the deviation its values set (kNone for a row no deviation is read from).
  enum class Deviation { kNone, kD, kG, kV, kF, kSpecular, kDiffuse, kAttenuation };
  std::vector<Deviation> deviation_;
  int count_ = 0;
  bool derive_V_ = false;
};

// The accuracy measurement of an approximated row from its statistics against the exact model.
Measurement approximationMeasurement(const Approximation& a, const TermStats& stats);

// The group of the BRDF stage's measurements of approximations.
inline constexpr const char* kApproximationsGroup = "approximations (declared in the mapping)";

}  // namespace pbrcheck::check
