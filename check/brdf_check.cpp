#include "check/brdf_check.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "check/robustness.h"
#include "check/sweep.h"
#include "gpu/gl_faults.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "io/error.h"
#include "io/files.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

constexpr const char* kBrdfInclude = "brdf/brdf.glsl";
constexpr const char* kStoresInclude = "check/kernels/brdf_term_stores.glsl";
constexpr GLuint kWorkgroupSize = 64;  // local_size_x of brdf_terms.comp

// `brdf` with its includes resolved, as the kernel sees it.
std::string resolvedText(const BrdfUnderTest& brdf) {
  gpu::IncludeOptions options;
  options.include_dirs = {gpu::shaderRoot()};
  return gpu::loadShaderSourceText(brdf, options).text;
}

// The sweep's samples [first, first + n): the cache's where it keeps them (a pure function of the
// sweep and the index, so the same values), generated otherwise, and kept where it records.
void samplesOf(const SweepSpec& sweep, int64_t first, int64_t n, const ReferenceReuse& cache,
               std::vector<BrdfSample>& out) {
  if (cache.reuse && cache.reuse->samples(first, n, out)) return;
  generateSamples(sweep, first, n, out);
  if (cache.record_into) cache.record_into->storeSamples(first, out);
}

std::string fmt(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string fmt(const glm::vec4& v, int n) {
  std::string s = "(";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + fmt(v[k]);
  return s + ")";
}

}  // namespace

BrdfUnderTest shippedBrdf() {
  const auto root = gpu::shaderRoot();
  return {kBrdfInclude, readTextFile(root / kBrdfInclude), root / "brdf"};
}

BrdfUnderTest userBrdf(const std::filesystem::path& file) {
  BrdfUnderTest b{file.string(), readTextFile(file), std::filesystem::absolute(file).parent_path()};
  // Entry points are looked for after includes are resolved, so a file may split itself up.
  const auto missing = missingEntryPoints(resolvedText(b));
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += "\n  " + m;
    throw InputError(file.string() + ": missing entry point" + (missing.size() > 1 ? "s" : "") +
                     " (see docs/BRING_YOUR_OWN_SHADER.md):" + list);
  }
  return b;
}

BrdfKernel::BrdfKernel(const BrdfUnderTest& brdf)
    : name_(brdf.display_name), layout_(brdfTermLayout(resolvedText(brdf))) {
  gpu::IncludeOptions options;
  options.overrides[kBrdfInclude] = brdf;
  options.overrides[kStoresInclude] = {std::string(kStoresInclude) + " (generated)",
                                       termStoresGlsl(layout_), gpu::shaderRoot() / "check"};
  program_ =
      gpu::Program::compute(gpu::loadProjectShader("check/kernels/brdf_terms.comp", options));
}

const std::vector<glm::vec4>& BrdfKernel::run(const std::vector<BrdfSample>& samples) {
  const gpu::WatchdogScope watchdog(name_ + " (the BRDF kernel)");
  const size_t n = samples.size();
  const size_t record = static_cast<size_t>(layout_.slots) * sizeof(glm::vec4);
  if (n > capacity_) {
    in_ = gpu::StorageBuffer(n * sizeof(BrdfSample));
    out_ = gpu::StorageBuffer(n * record);
    capacity_ = n;
  }
  in_.upload(samples.data(), n * sizeof(BrdfSample));
  in_.bindBase(0);
  out_.bindBase(1);
  glUseProgram(program_.id());
  glUniform1ui(program_.uniform("u_count"), static_cast<GLuint>(n));
  // At most 65535 groups per dimension (the GL 4.3 minimum): larger batches spread along y, and
  // the kernel folds (x, y) back into one index.
  const GLuint groups = static_cast<GLuint>((n + kWorkgroupSize - 1) / kWorkgroupSize);
  const GLuint x = std::max<GLuint>(1, std::min<GLuint>(groups, 65535u));
  glDispatchCompute(x, (groups + x - 1) / x, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  records_.resize(n * static_cast<size_t>(layout_.slots));
  out_.readInto(records_.data(), n * record);
  glUseProgram(0);
  gpu::checkGlFaults("glDispatchCompute of the BRDF kernel (" + name_ + ")");
  return records_;
}

BrdfCheck brdfCheckOf(std::vector<TermStats> all,
                      const std::vector<const Approximation*>& approximation_of, bool strict,
                      const std::function<void(Row&)>& place) {
  BrdfCheck out;
  for (size_t t = 0; t < all.size(); ++t) {
    TermStats& stats = all[t];
    if (const Approximation* a = t < approximation_of.size() ? approximation_of[t] : nullptr) {
      out.approximations.push_back(approximationMeasurement(*a, stats));
      continue;
    }
    Row row{"", std::move(stats), "", ""};
    row.robustness = row.name() == kRobustnessRow;
    // A robustness row is a warning unless --strict; every other row is a check.
    row.enforced = !row.robustness || strict;
    // A robustness row names a configuration only where a value there is not finite.
    if (row.stats.worst.sample >= 0 && !(row.robustness && row.stats.failures == 0)) place(row);
    out.rows.push_back(std::move(row));
  }
  return out;
}

BrdfCheck checkBrdf(BrdfKernel& kernel, const SweepSpec& sweep, const ref::BrdfModel& model,
                    const BrdfCheckOptions& options, util::Progress& progress) {
  BrdfComparer comparer(kernel.layout(), model, options.approximations, options.reference);
  if (options.outcome_only) comparer.keepOutcomeOnly();
  const IndexRange range = options.configurations.value_or(IndexRange{0, sweep.count});
  if (range.begin % kBrdfChunk != 0 || range.begin < 0 || range.end > sweep.count)
    throw std::invalid_argument("checkBrdf: configurations not on a chunk of the sweep");
  std::vector<BrdfSample> samples;
  for (int64_t first = range.begin; first < range.end; first += options.batch) {
    const int64_t n = std::min(options.batch, range.end - first);
    samplesOf(sweep, first, n,
              options.approximations.empty() ? options.reference : ReferenceReuse{}, samples);
    comparer.add(first, samples, kernel.run(samples));
    progress.advance(n);
  }
  const ApproximatedRows approximated(kernel.layout(), options.approximations);
  std::vector<const Approximation*> approximation_of;
  for (size_t t = 0; t < kernel.layout().terms.size(); ++t)
    approximation_of.push_back(approximated.of(t));
  auto place = [&](Row& row) {
    const WorstValue& w = row.stats.worst;
    const BrdfSample s = generateSample(sweep, w.sample);
    row.where = "sample " + std::to_string(w.sample) + ", " +
                row.stats.components.at(static_cast<size_t>(w.component));
    row.inputs = describeSample(s);
    if (row.robustness)
      row.inputs += "; model undefined: " + std::string(describe(singularityOf(s, model)));
  };
  const std::vector<TermStats> all = comparer.finish();
  BrdfCheck out = brdfCheckOf(all, approximation_of, options.strict, place);
  if (options.approximations.empty()) {
    const ReferenceReuse& cache = options.reference;
    for (size_t t = 0; t < cache.unchanged.size() && cache.reuse; ++t)
      if (cache.unchanged[t]) out.rows.at(t) = cache.reuse->row(t);
    if (cache.record_into) cache.record_into->storeRows(out.rows);
  }
  if (options.keep_partials) {
    const std::vector<AccumulatorState> states = comparer.states();
    for (size_t t = 0; t < all.size(); ++t) {
      // Every term as a row, an approximated one too, with its worst value's place.
      PartialTerm p{Row{"", all[t], "", ""}, states[t]};
      p.row.robustness = p.row.name() == kRobustnessRow;
      if (p.row.stats.worst.sample >= 0) place(p.row);
      out.partials.push_back(std::move(p));
    }
  }
  return out;
}

std::vector<Row> checkBrdf(BrdfKernel& kernel, const SweepSpec& sweep, const ref::BrdfModel& model,
                           int64_t batch, util::Progress& progress, bool strict) {
  BrdfCheckOptions options;
  options.batch = batch;
  options.strict = strict;
  return checkBrdf(kernel, sweep, model, options, progress).rows;
}

std::vector<bool> unchangedRows(BrdfKernel& kernel, const SweepSpec& sweep,
                                const ref::BrdfModel& model, const BrdfReferenceCache& reference,
                                int64_t batch) {
  const BrdfTermLayout& layout = kernel.layout();
  const size_t rows = layout.terms.size();
  std::vector<bool> unchanged(rows, false);
  if (!reference.sameLayout(layout) || !reference.holdsRows() || reference.range().begin != 0 ||
      reference.range().end < sweep.count)
    return unchanged;
  unchanged.assign(rows, true);
  size_t left = rows;  // rows still unchanged
  const auto stride = static_cast<size_t>(layout.slots);
  std::vector<BrdfSample> samples;
  for (int64_t first = 0; first < sweep.count && left > 0; first += batch) {
    const int64_t n = std::min(batch, sweep.count - first);
    samplesOf(sweep, first, n, {nullptr, &reference, {}}, samples);
    const std::vector<glm::vec4>& records = kernel.run(samples);
    for (int64_t k = 0; k < n && left > 0; ++k) {
      const auto u = static_cast<size_t>(k);
      // Only the robustness row looks at a configuration where the model is undefined.
      if (singularityOf(samples[u], model) != Singularity::kNone) continue;
      for (size_t t = 0; t < rows; ++t)
        if (unchanged[t] && !reference.sameRow(first + k, t, &records[u * stride])) {
          unchanged[t] = false;
          --left;
        }
    }
  }
  return unchanged;
}

std::string describeSample(const BrdfSample& s) {
  std::ostringstream o;
  o << "N = " << fmt(s.N, 3) << ", V = " << fmt(s.V, 3) << ", L = " << fmt(s.L, 3)
    << ", base color = " << fmt(s.color_roughness, 3)
    << ", roughness = " << fmt(s.color_roughness.w) << ", metalness = " << fmt(s.material.x)
    << ", P = " << fmt(s.P, 3) << ", light position = " << fmt(s.light_position_range, 3)
    << ", range = " << fmt(s.light_position_range.w)
    << ", light color = " << fmt(s.light_color_intensity, 3)
    << ", intensity = " << fmt(s.light_color_intensity.w);
  return o.str();
}

}  // namespace pbrcheck::check
