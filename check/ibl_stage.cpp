#include "check/ibl_stage.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "check/dfg_oracles.h"
#include "check/sweep.h"
#include "gpu/shader_library.h"
#include "ibl/bake_output.h"
#include "ibl/environments.h"
#include "util/stopwatch.h"

namespace pbrcheck::check {
namespace {

using Kind = StageImage::Kind;

std::string format(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// Environments by spec, each loaded once.
class Environments {
 public:
  const Image& operator()(const std::string& spec) {
    auto it = images_.find(spec);
    if (it == images_.end()) it = images_.emplace(spec, ibl::loadEnvironment(spec)).first;
    return it->second;
  }

 private:
  std::map<std::string, Image> images_;
};

// The rows of one bake and its lookups, without and with energy compensation.
std::vector<Row> equivalenceRows(const ibl::BakeResult& bake, const ibl::Baker& baker,
                                 IblLookupKernel& lookups, const std::vector<BrdfSample>& samples,
                                 IblReferenceCache* cache, const ref::BrdfModel& model,
                                 const std::string& env, BakeComparison* bake_out = nullptr) {
  BakeComparison b = compareBake(bake, model, cache, env.empty() ? "" : "bake: " + env);
  std::vector<Row> rows = std::move(b.rows);
  const std::string group = env.empty() ? "" : "lookups: " + env;
  for (bool energy : {false, true}) {
    auto more = compareLookups(samples, lookups.run(samples, bake, baker, energy), bake, energy,
                               model, group);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  if (bake_out) *bake_out = std::move(b);
  return rows;
}

StageImage image(std::string id, const std::string& group, std::string caption, Kind kind,
                 Image pixels, std::vector<std::string> channels = {}) {
  StageImage im;
  im.id = std::move(id);
  im.group = group;
  im.caption = std::move(caption);
  im.kind = kind;
  im.file = "images/" + im.id + ".exr";
  im.exr.channel_names = std::move(channels);
  im.image = std::move(pixels);
  return im;
}

// The GPU's DFG table, the reference's and the per-texel error over the tolerance.
void addDfgImages(StageResult& r, const ibl::BakeResult& bake, BakeComparison& b,
                  const std::string& env) {
  Image gpu = b.dfg_reference;
  const auto& L = bake.layout.dfg;
  for (int64_t k = 0; k < int64_t{L.width} * L.height; ++k)
    for (int c = 0; c < 2; ++c)
      gpu.pixels[static_cast<size_t>(3 * k + c)] = bake.env[static_cast<size_t>(L.offset + k)][c];
  r.images.push_back(image("dfg_gpu", env, "GPU", Kind::kTable, std::move(gpu)));
  r.images.push_back(
      image("dfg_reference", env, "reference (double)", Kind::kTable, std::move(b.dfg_reference)));
  r.images.push_back(
      image("dfg_error", env, "error / tolerance", Kind::kError, std::move(b.dfg_error), {"Y"}));
}

// Each prefiltered level as a cube cross, captioned with its equivalence row's err/tol.
void addLevelImages(StageResult& r, const ibl::BakeResult& bake, const std::string& env) {
  const auto& layout = bake.layout.prefiltered;
  for (int l = 0; l < layout.levels; ++l) {
    const Row* row = r.row("prefilterRadiance L" + std::to_string(l), "bake: " + env);
    const int n = layout.levelSize(l);
    std::string caption = "L" + std::to_string(l) + " · roughness " +
                          format("%.3g", bake.params.levelRoughness(l)) + " · " +
                          std::to_string(n) + "² · err/tol " +
                          format("%.3g", row ? row->stats.max_bound_ratio : NAN);
    r.images.push_back(image("prefiltered_" + ibl::environmentStem(env) + "_L" + std::to_string(l),
                             env, caption, Kind::kRadiance,
                             ibl::cubeCrossImage(bake.env, layout, l)));
  }
}

void addAccuracy(StageResult& r, const BakeAccuracy& a, const AccuracyThresholds& t) {
  const std::string& env = a.environment;
  auto add = [&](std::string name, const ErrorSummary& e, double value,
                 std::optional<double> threshold) {
    r.measurements.push_back({env, std::move(name), value, threshold, e.worst_where});
  };
  add("DFG max absolute error", a.dfg, a.dfg.max, t.dfg_max_abs);
  add("DFG RMS absolute error", a.dfg, a.dfg.rms, std::nullopt);
  const LevelAccuracy* worst = nullptr;
  for (const auto& l : a.prefiltered) {
    const std::string level = "prefiltered L" + std::to_string(l.level) + " (roughness " +
                              format("%.3f", l.roughness) + ")";
    add(level + " RMS relative error", l.relative, l.relative.rms, std::nullopt);
    add(level + " max relative error", l.relative, l.relative.max, std::nullopt);
    if (!worst || l.relative.rms > worst->relative.rms) worst = &l;
  }
  if (worst)
    r.measurements.push_back({env, "prefiltered RMS relative error, worst level",
                              worst->relative.rms, t.prefiltered_rms_rel,
                              "L" + std::to_string(worst->level)});
  add("irradiance RMS relative error", a.irradiance, a.irradiance.rms, t.irradiance_rms_rel);
  add("irradiance max relative error", a.irradiance, a.irradiance.max, t.irradiance_max_rel);
  add("irradiance by 3-band SH, RMS relative error", a.irradiance_sh, a.irradiance_sh.rms,
      std::nullopt);
  add("irradiance by 3-band SH, max relative error", a.irradiance_sh, a.irradiance_sh.max,
      std::nullopt);
}

// The split sum against the full integral, per environment, with the white furnace as the
// control (there the split sum is exact, and what remains is the truth's own quadrature).
void addSplitSum(StageResult& r, const IblStageOptions& o, const ref::BrdfModel& model,
                 Environments& images, double threshold, util::Progress& progress) {
  if (o.split_sum_environments.empty()) return;
  DataTable t{"split_sum",
              "The split sum prefiltered(R) (A + B) against the full integral of a white metal's "
              "specular lobe, luminance (Rec. 709)",
              {"environment", "normal", "roughness", "NoV", "truth", "split_sum", "relative_error"},
              {}};
  std::vector<std::string> envs = o.split_sum_environments;
  envs.push_back("builtin:white");
  std::string all;
  for (const auto& spec : o.split_sum_environments) all += (all.empty() ? "" : ", ") + spec;
  Measurement worst{all, "split-sum max relative error", 0.0, threshold, ""};
  for (const auto& spec : envs) {
    progress.relabel("IBL accuracy: split sum over " + spec);
    for (const auto& e : measureSplitSum(images(spec), spec, o.accuracy_bake.dfg_geometry, model)) {
      t.rows.push_back(
          {e.environment, e.normal, e.roughness, e.NoV, e.truth, e.split, e.relative_error});
      if (spec != "builtin:white" && std::abs(e.relative_error) > worst.value) {
        worst.value = std::abs(e.relative_error);
        worst.where = spec + ", " + e.normal + " normal, roughness " + format("%.2f", e.roughness) +
                      ", NoV " + format("%.2f", e.NoV);
      }
    }
  }
  r.tables.push_back(std::move(t));
  r.measurements.push_back(std::move(worst));
}

// A white metal in the baked white furnace: E(mu) by quadrature and the GPU's computeIBL.
void addFurnace(StageResult& r, const IblStageOptions& o, const ref::BrdfModel& model,
                IblLookupKernel& lookups, const AccuracyThresholds& thresholds) {
  ibl::Baker baker(o.equivalence_bake);
  const ibl::BakeResult white = baker.bake(ibl::builtinEnvironment("white", 256, 128));
  DataTable t{"furnace",
              "White furnace: a white metal in a uniform white environment; E(mu) by quadrature, "
              "the GPU's computeIBL without and with energy compensation",
              {"roughness", "NoV", "albedo", "gpu_single_scatter", "gpu_compensated"},
              {}};
  double dev = 0.0, single = 0.0;
  for (const auto& f : measureFurnace(lookups, baker, white, model)) {
    t.rows.push_back({f.roughness, f.NoV, f.albedo, f.gpu_single, f.gpu_compensated});
    dev = std::max(dev, std::abs(f.gpu_compensated - 1.0));
    single = std::max(single, std::abs(f.gpu_single - f.albedo));
  }
  r.tables.push_back(std::move(t));
  r.measurements.push_back({"builtin:white", "furnace: compensated white metal, max |L - 1|", dev,
                            thresholds.furnace_compensated_max_dev, ""});
  r.measurements.push_back({"builtin:white", "furnace: single scattering, max |GPU - E(mu)|",
                            single, thresholds.furnace_single_max_abs, ""});
}

// A, B of a bake's DFG table, whichever form it holds.
Image dfgTableAB(const ibl::BakeResult& bake) {
  Image t = ibl::dfgImage(bake);
  if (bake.params.dfg_form == ref::DfgForm::kMultiscatter)
    for (size_t k = 0; k < t.pixels.size(); k += 2) {
      const float B = t.pixels[k], sum = t.pixels[k + 1];
      t.pixels[k] = sum - B;
      t.pixels[k + 1] = B;
    }
  return t;
}

// The shipped bake on each accuracy environment against the truth of its input, and the DFG
// table's oracles on the first one's table.
void addShippedBake(StageResult& r, const IblStageOptions& o, const ref::BrdfModel& model,
                    Environments& images, const AccuracyThresholds& thresholds,
                    util::Progress& progress) {
  for (size_t k = 0; k < o.accuracy_environments.size(); ++k) {
    const std::string& spec = o.accuracy_environments[k];
    progress.relabel("IBL accuracy: " + spec + " (bake at " + std::to_string(o.accuracy_bake.size) +
                     ")");
    ibl::Baker baker(o.accuracy_bake);
    const ibl::BakeResult bake = baker.bake(images(spec));
    addAccuracy(r, measureBake(bake, images(spec), spec, model, o.accuracy), thresholds);
    if (k == 0)
      for (auto& m : dfgOracles(dfgTableAB(bake), thresholds.dfg_oracles,
                                "shipped table, " + std::to_string(o.accuracy_bake.dfg_size) + "²"))
        r.measurements.push_back(std::move(m));
    progress.advance();
  }
}

// The equivalence bake's levels of each accuracy environment, captioned also with the shipped
// bake's error against the truth at that level.
void captionAccuracy(StageResult& r) {
  for (auto& im : r.images) {
    const auto at = im.id.rfind("_L");
    if (im.id.rfind("prefiltered_", 0) != 0 || at == std::string::npos) continue;
    const std::string level = im.id.substr(at + 2);
    for (const auto& m : r.measurements)
      if (m.group == im.group && m.name.rfind("prefiltered L" + level + " ", 0) == 0 &&
          m.name.find("RMS") != std::string::npos)
        im.caption += " · RMS vs truth " + format("%.3g", m.value) + " (shipped bake)";
  }
}

nlohmann::json parametersOf(const IblStageOptions& o) {
  return {{"equivalence_bake", ibl::bakeParamsJson(o.equivalence_bake)},
          {"accuracy_bake", ibl::bakeParamsJson(o.accuracy_bake)},
          {"equivalence_environments", o.equivalence_environments},
          {"accuracy_environments", o.accuracy_environments},
          {"split_sum_environments", o.split_sum_environments},
          {"lookup_samples", o.lookup_samples},
          {"accuracy_texels_per_axis", o.accuracy.texels_per_axis}};
}

}  // namespace

ibl::BakeParams IblStageOptions::smallBake() {
  ibl::BakeParams p;
  p.size = 32;  // levels 32 .. 2
  p.irradiance_size = 8;
  p.irradiance_source_size = 16;
  p.dfg_size = 32;
  return p;
}

std::filesystem::path shippedIblMutantsFile() { return gpu::shaderRoot() / "ibl/mutants.json"; }

MutantOutcome runIblMutant(const Mutant& m, const Image& environment, const ibl::BakeParams& params,
                           const std::vector<BrdfSample>& samples, IblReferenceCache& cache,
                           const ref::BrdfModel& model) {
  const gpu::IncludeOptions overrides = mutantOverride(m);
  try {
    ibl::Baker baker(params, overrides);
    IblLookupKernel kernel(overrides);
    // A mutant of the lookups alone bakes what the checked kernels baked: their bake is taken.
    const bool same_bake = cache.bake && ibl::isBakeOf(*cache.bake, baker.key(), environment);
    std::optional<ibl::BakeResult> own;
    if (same_bake)
      baker.adopt(cache.bake->result);
    else
      own = baker.bake(environment);
    const ibl::BakeResult& bake = same_bake ? cache.bake->result : *own;
    return mutantOutcome(m, equivalenceRows(bake, baker, kernel, samples, &cache, model, ""));
  } catch (const gpu::ShaderError& e) {
    return uncompiledMutant(m, e.what());
  }
}

namespace {

// The equivalence of the bake and the lookups on each environment (the first's reference into
// `cache`, for the mutants), and the accuracy of the shipped bake: the stage's own checks.
void addIblChecks(StageResult& r, const IblStageOptions& o, const ref::BrdfModel& model,
                  Environments& images, const std::vector<BrdfSample>& samples,
                  IblReferenceCache& cache, util::Progress& progress) {
  IblLookupKernel lookups;
  progress.start("IBL equivalence", static_cast<int64_t>(o.equivalence_environments.size()));
  for (size_t e = 0; e < o.equivalence_environments.size(); ++e) {
    const std::string& spec = o.equivalence_environments[e];
    const util::Stopwatch env_clock;
    progress.relabel("IBL equivalence: " + spec);
    ibl::Baker baker(o.equivalence_bake);
    ibl::BakeResult bake = baker.bake(images(spec));
    BakeComparison dfg;
    auto rows = equivalenceRows(bake, baker, lookups, samples, e == 0 ? &cache : nullptr, model,
                                spec, &dfg);
    r.rows.insert(r.rows.end(), rows.begin(), rows.end());
    if (e == 0) addDfgImages(r, bake, dfg, spec);
    addLevelImages(r, bake, spec);
    r.timing.phases.push_back(
        {"equivalence " + spec + " (bake " + format("%.0f", bake.total_ms) + " ms on the GPU)",
         env_clock.seconds()});
    if (e == 0) {  // for the mutants of the lookups alone
      cache.bake =
          std::make_shared<const ibl::KeyedBake>(ibl::KeyedBake{baker.key(), std::move(bake)});
    }
    progress.advance();
  }
  progress.finish();

  util::Stopwatch clock;
  auto phase = [&](std::string name) {
    r.timing.phases.push_back({std::move(name), clock.seconds()});
    clock.restart();
  };
  const AccuracyThresholds thresholds = loadAccuracyThresholds();
  progress.start("IBL accuracy", static_cast<int64_t>(o.accuracy_environments.size()), false);
  addShippedBake(r, o, model, images, thresholds, progress);
  phase("accuracy: the shipped bake against the truth");
  addSplitSum(r, o, model, images, thresholds.split_sum_max_rel, progress);
  phase("accuracy: the split sum against the full integral");
  progress.relabel("IBL accuracy: white furnace");
  addFurnace(r, o, model, lookups, thresholds);
  captionAccuracy(r);
  progress.finish();
  phase("accuracy: the white furnace");
}

}  // namespace

StageResult runIblStage(const IblStageOptions& o, const ref::BrdfModel& model,
                        util::Progress& progress) {
  const util::Stopwatch clock;
  StageResult r;
  r.id = "ibl";
  r.title = "Image-based lighting";
  r.parameters = parametersOf(o);
  recordPart(r, o.part);
  Environments images;
  // Every input first, so that a bad file stops the run before any work.
  for (const auto* list :
       {&o.equivalence_environments, &o.accuracy_environments, &o.split_sum_environments})
    for (const auto& spec : *list) images(spec);
  const auto samples = generateSamples(defaultSweep(), 0, o.lookup_samples);

  IblReferenceCache cache;  // the first environment's reference, reused by the mutants
  if (o.part.checks()) addIblChecks(r, o, model, images, samples, cache, progress);
  if (o.mutants && !o.equivalence_environments.empty()) {
    const std::string& spec = o.equivalence_environments.front();
    runMutants(r, loadMutants(shippedIblMutantsFile()).mutants, o.part, "IBL mutants",
               "mutants on " + spec, progress, [&](const Mutant& m) {
                 return runIblMutant(m, images(spec), o.equivalence_bake, samples, cache, model);
               });
  }
  r.timing.seconds = clock.seconds();
  return r;
}

}  // namespace pbrcheck::check
