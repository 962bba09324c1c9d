#include "check/ibl_validation.h"

#include <chrono>
#include <map>
#include <optional>

#include "check/sweep.h"
#include "gpu/shader_library.h"
#include "ibl/environments.h"

namespace pbrcheck::check {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool comparisonPasses(const IblEquivalence& e) {
  return e.bake.pass() && e.lookups.pass() && e.lookups_compensated.pass();
}

// Rows of the compensated lookups that carry the compensation: named apart in reports.
IblComparison compensatedRows(IblComparison c) {
  std::vector<IblRow> rows;
  for (auto& r : c.rows)
    if (r.stats.term == "specular-color" || r.stats.term == "ibl") {
      r.stats.term += "-compensated";
      rows.push_back(std::move(r));
    }
  c.rows = std::move(rows);
  return c;
}

}  // namespace

ibl::BakeParams IblValidationOptions::smallBake() {
  ibl::BakeParams p;
  p.size = 32;  // levels 32 .. 2
  p.irradiance_size = 8;
  p.irradiance_source_size = 16;
  p.dfg_size = 32;
  return p;
}

std::filesystem::path shippedIblMutantsFile() { return gpu::shaderRoot() / "ibl/mutants.json"; }

bool IblValidation::equivalencePass() const {
  for (const auto& e : equivalence)
    if (!comparisonPasses(e)) return false;
  return true;
}

bool IblValidation::accuracyPass() const {
  for (const auto& c : accuracy_checks)
    if (!c.pass()) return false;
  return true;
}

bool IblValidation::pass() const {
  if (!equivalencePass() || !accuracyPass()) return false;
  for (const auto& m : mutants)
    if (!m.caught || !m.compiled) return false;
  return true;
}

MutantOutcome runIblMutant(const Mutant& m, const Image& environment, const ibl::BakeParams& params,
                           const std::vector<BrdfSample>& samples, IblReferenceCache& cache,
                           const ref::BrdfModel& model) {
  MutantOutcome out;
  out.mutant = m;
  const gpu::IncludeOptions overrides = mutantOverride(m);
  try {
    ibl::Baker baker(params, overrides);
    IblLookupKernel kernel(overrides);
    const ibl::BakeResult bake = baker.bake(environment);
    IblEquivalence eq;
    eq.bake = compareBake(bake, model, &cache);
    eq.lookups =
        compareLookups(samples, kernel.run(samples, bake, baker, false), bake, false, model);
    eq.lookups_compensated = compensatedRows(
        compareLookups(samples, kernel.run(samples, bake, baker, true), bake, true, model));
    for (const auto* c : {&eq.bake, &eq.lookups, &eq.lookups_compensated})
      for (const auto& r : c->rows) {
        if (!r.stats.pass()) out.caught_by.push_back(r.stats.term);
        out.failures += r.stats.failures;
        out.max_bound_ratio = std::max(out.max_bound_ratio, r.stats.max_bound_ratio);
      }
    out.caught = !out.caught_by.empty();
  } catch (const gpu::ShaderError& e) {
    out.compiled = false;
    out.compile_log = e.what();
  }
  return out;
}

IblValidation validateIbl(const IblValidationOptions& o, const ref::BrdfModel& model,
                          const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  IblValidation v;
  v.equivalence_bake = o.equivalence_bake;
  v.accuracy_bake = o.accuracy_bake;
  std::map<std::string, Image> images;
  auto image = [&](const std::string& spec) -> const Image& {
    auto it = images.find(spec);
    if (it == images.end()) it = images.emplace(spec, ibl::loadEnvironment(spec)).first;
    return it->second;
  };
  // Every input first, so that a bad file stops the run before any work.
  for (const auto* list :
       {&o.equivalence_environments, &o.accuracy_environments, &o.split_sum_environments})
    for (const auto& spec : *list) image(spec);
  const auto samples = generateSamples(defaultSweep(), 0, o.lookup_samples);

  IblReferenceCache cache;  // the first environment's reference, reused by the mutants
  IblLookupKernel lookups;
  for (size_t e = 0; e < o.equivalence_environments.size(); ++e) {
    const std::string& spec = o.equivalence_environments[e];
    say("IBL equivalence: " + spec);
    ibl::Baker baker(o.equivalence_bake);
    IblEquivalence eq;
    eq.environment = spec;
    const ibl::BakeResult bake = baker.bake(image(spec));
    eq.bake_ms = bake.total_ms;
    eq.bake = compareBake(bake, model, e == 0 ? &cache : nullptr);
    eq.lookups =
        compareLookups(samples, lookups.run(samples, bake, baker, false), bake, false, model);
    eq.lookups_compensated = compensatedRows(
        compareLookups(samples, lookups.run(samples, bake, baker, true), bake, true, model));
    eq.result = bake;
    v.equivalence.push_back(std::move(eq));
  }

  const AccuracyThresholds thresholds = loadAccuracyThresholds();
  for (const auto& spec : o.accuracy_environments) {
    say("IBL accuracy: " + spec + " (bake at " + std::to_string(o.accuracy_bake.size) + ")");
    ibl::Baker baker(o.accuracy_bake);
    const ibl::BakeResult bake = baker.bake(image(spec));
    v.accuracy.push_back(measureBake(bake, image(spec), spec, model, o.accuracy));
    const BakeAccuracy& a = v.accuracy.back();
    v.accuracy_checks.push_back(
        {"DFG max absolute error (" + spec + ")", a.dfg.max, thresholds.dfg_max_abs});
    double worst_rms = 0.0;
    for (const auto& l : a.prefiltered) worst_rms = std::max(worst_rms, l.relative.rms);
    v.accuracy_checks.push_back({"prefiltered RMS relative error, worst level (" + spec + ")",
                                 worst_rms, thresholds.prefiltered_rms_rel});
    v.accuracy_checks.push_back({"irradiance RMS relative error (" + spec + ")", a.irradiance.rms,
                                 thresholds.irradiance_rms_rel});
    v.accuracy_checks.push_back({"irradiance max relative error (" + spec + ")", a.irradiance.max,
                                 thresholds.irradiance_max_rel});
  }
  for (const auto& spec : o.split_sum_environments) {
    say("split-sum accuracy: " + spec);
    const auto s = measureSplitSum(image(spec), spec, o.accuracy_bake.dfg_geometry, model);
    v.split_sum.insert(v.split_sum.end(), s.begin(), s.end());
  }
  if (!o.split_sum_environments.empty()) {
    // The white furnace is the control: there the split sum is exact, and what remains is the
    // ground truth's own quadrature error.
    say("split-sum accuracy: builtin:white (control)");
    const auto s = measureSplitSum(ibl::builtinEnvironment("white", 1024, 512), "builtin:white",
                                   o.accuracy_bake.dfg_geometry, model);
    v.split_sum.insert(v.split_sum.end(), s.begin(), s.end());
  }
  if (!v.split_sum.empty()) {
    double worst = 0.0;
    for (const auto& s : v.split_sum)
      if (s.environment != "builtin:white") worst = std::max(worst, std::abs(s.relative_error));
    v.accuracy_checks.push_back(
        {"split-sum max relative error", worst, thresholds.split_sum_max_rel});
  }
  {
    say("white furnace");
    ibl::Baker baker(o.equivalence_bake);
    const ibl::BakeResult white = baker.bake(ibl::builtinEnvironment("white", 256, 128));
    v.furnace = measureFurnace(lookups, baker, white, model);
    double dev = 0.0, single = 0.0;
    for (const auto& f : v.furnace) {
      dev = std::max(dev, std::abs(f.gpu_compensated - 1.0));
      single = std::max(single, std::abs(f.gpu_single - f.albedo));
    }
    v.accuracy_checks.push_back({"furnace: compensated white metal, max |L - 1|", dev,
                                 thresholds.furnace_compensated_max_dev});
    v.accuracy_checks.push_back({"furnace: single scattering, max |GPU - E(mu)|", single,
                                 thresholds.furnace_single_max_abs});
  }
  v.seconds = secondsSince(t0);

  if (o.mutants && !o.equivalence_environments.empty()) {
    const auto t1 = std::chrono::steady_clock::now();
    const std::string& spec = o.equivalence_environments.front();
    for (const auto& m : loadMutants(shippedIblMutantsFile()).mutants) {
      say("IBL mutant " + m.id);
      v.mutants.push_back(runIblMutant(m, image(spec), o.equivalence_bake, samples, cache, model));
    }
    v.seconds_mutants = secondsSince(t1);
  }
  return v;
}

}  // namespace pbrcheck::check
