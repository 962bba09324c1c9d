#include "check/brdf_stage.h"

#include <optional>

#include "gpu/shader_library.h"
#include "util/stopwatch.h"

namespace pbrcheck::check {

std::filesystem::path shippedMutantsFile() { return gpu::shaderRoot() / "brdf/mutants.json"; }

nlohmann::json toJson(const ref::BrdfModel& m) {
  return {{"geometry", std::string(ref::name(m.geometry))},
          {"diffuse", std::string(ref::name(m.diffuse))},
          {"light", std::string(ref::name(m.falloff))},
          {"f90", std::string(ref::name(m.f90))},
          {"light_distance_floor", m.light_distance_floor},
          {"light_cutoff", m.light_cutoff},
          {"min_roughness", m.min_roughness},
          {"min_NoV", m.min_NoV},
          {"min_specular_denominator", m.min_denominator},
          {"dielectric_f0", m.dielectric_f0}};
}

nlohmann::json toleranceJson() {
  return {{"rule", "|gpu - ref| <= factor * fp32 bound + FLT_MIN (GLSL 4.60 4.7.1)"},
          {"factor", kBoundSafetyFactor},
          {"relative_error_floor", kRelativeErrorFloor}};
}

MutantOutcome runMutant(const BrdfUnderTest& base, const Mutant& mutant, const SweepSpec& sweep,
                        const ref::BrdfModel& model,
                        const std::vector<Approximation>& approximations,
                        const BrdfReferenceCache* reference) {
  const BrdfUnderTest mutated = applyMutant(base, mutant);
  std::optional<BrdfKernel> kernel;
  try {
    kernel.emplace(mutated);
  } catch (const gpu::ShaderError& e) {
    return uncompiledMutant(mutant, e.what());
  }
  BrdfCheckOptions options;
  options.approximations = approximations;
  options.reference.reuse = reference;
  // Smaller batches than the stage's own check: a mutant's buffers are allocated afresh for each
  // of them, and the statistics merge in whole chunks, the same for any batch of whole chunks.
  options.batch = 8 * kBrdfChunk;
  // The rows the mutant leaves as they were in every configuration are the checked shader's
  // (found by a pass of the GPU alone): only the others are compared.
  if (reference && approximations.empty())
    options.reference.unchanged = unchangedRows(*kernel, sweep, model, *reference, options.batch);
  // A mapping's approximations are measured from the full statistics (the p99, the worst values).
  options.outcome_only = approximations.empty();
  const BrdfCheck check = checkBrdf(*kernel, sweep, model, options, util::silentProgress());
  return mutantOutcome(mutant, check.rows, check.approximations);
}

StageResult runBrdfStage(const BrdfStageOptions& o, util::Progress& progress) {
  const util::Stopwatch clock;
  StageResult r;
  r.id = "brdf";
  r.title = "BRDF";
  r.parameters = {{"brdf", o.brdf.display_name},
                  {"sweep_source", o.sweep_source},
                  {"sweep", nlohmann::json::parse(toJson(o.sweep))},
                  {"model", toJson(o.model)},
                  {"strict", o.strict},
                  {"approximations", toJson(o.approximations)},
                  {"tolerance", toleranceJson()}};
  // The checked shader's reference values, for the mutants (check/brdf_reference_cache.h).
  std::optional<BrdfReferenceCache> reference;
  {
    BrdfKernel kernel(o.brdf);
    BrdfCheckOptions options;
    options.strict = o.strict;
    options.approximations = o.approximations;
    if (!o.part.shard.whole()) {
      options.configurations = shardRange(o.sweep.count, kBrdfChunk, o.part.shard);
      options.keep_partials = true;
      recordPart(r, o.part, options.configurations);
    }
    const IndexRange range = options.configurations.value_or(IndexRange{0, o.sweep.count});
    if (o.mutants && o.approximations.empty() &&
        BrdfReferenceCache::bytesFor(kernel.layout(), range.size()) <=
            BrdfReferenceCache::kMaxBytes)
      options.reference.record_into = &reference.emplace(kernel.layout(), range);
    progress.start("BRDF sweep",
                   options.configurations ? options.configurations->size() : o.sweep.count);
    BrdfCheck check = checkBrdf(kernel, o.sweep, o.model, options, progress);
    r.rows = std::move(check.rows);
    r.measurements = std::move(check.approximations);
    r.partials = std::move(check.partials);
    progress.finish();
  }
  r.timing.phases.push_back({"sweep", clock.seconds()});
  if (o.mutants)
    runMutants(r, o.mutants->mutants, o.part, "BRDF mutants", "mutants", progress,
               [&](const Mutant& m) {
                 return runMutant(o.brdf, m, o.sweep, o.model, o.approximations,
                                  reference ? &*reference : nullptr);
               });
  r.timing.seconds = clock.seconds();
  return r;
}

}  // namespace pbrcheck::check
