#include "check/frame_validation.h"

#include <chrono>

#include "check/ibl_validation.h"
#include "gpu/program.h"
#include "gpu/shader_library.h"

namespace pbrcheck::check {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void collect(const FrameComparison& c, MutantOutcome& out) {
  for (const auto& r : c.rows) {
    if (!r.stats.pass()) out.caught_by.push_back(r.stats.term);
    out.failures += r.stats.failures;
    out.max_bound_ratio = std::max(out.max_bound_ratio, r.stats.max_bound_ratio);
  }
  out.caught = !out.caught_by.empty();
}

}  // namespace

scene::Scene frameCheckScene(int width, int height) {
  scene::Scene s = scene::defaultScene(
      {"entities.sphere.material.maps.emissive=true", "entities.sphere.material.maps.opacity=true",
       "entities.sphere.material.emissive=[2.0, 1.5, 1.0]", "post.exposure=1.3", "light.range=6"});
  s.width = width;
  s.height = height;
  return s;
}

render::RendererOptions frameCheckRendererOptions() {
  render::RendererOptions o;
  o.bake = IblValidationOptions::smallBake();
  return o;
}

std::filesystem::path frameMutantsFile() { return gpu::shaderRoot() / "render/mutants.json"; }

bool FrameValidation::pass() const {
  if (!comparison.pass()) return false;
  for (const auto& m : mutants)
    if (!m.caught) return false;
  return true;
}

MutantOutcome runFrameMutant(const Mutant& m, const scene::Scene& s,
                             const render::RendererOptions& options, const ref::BrdfModel& model) {
  MutantOutcome out;
  out.mutant = m;
  render::RendererOptions o = options;
  const gpu::IncludeOptions mutant = mutantOverride(m);
  o.overrides.overrides.insert(mutant.overrides.begin(), mutant.overrides.end());
  try {
    render::Renderer renderer(s, o);
    collect(checkFrame(renderer.renderRecorded(), renderer, model), out);
  } catch (const gpu::ShaderError& e) {
    out.compiled = false;
    out.compile_log = e.what();
  }
  return out;
}

FrameValidation validateFrame(const scene::Scene& s, const render::RendererOptions& options,
                              bool mutants, const ref::BrdfModel& model,
                              const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  FrameValidation v;
  v.width = s.width;
  v.height = s.height;
  if (progress)
    progress("frame: pixel check of " + std::to_string(s.width) + " x " + std::to_string(s.height) +
             " pixels");
  {
    render::Renderer renderer(s, options);
    const render::Frame frame = renderer.renderRecorded();
    v.comparison = checkFrame(frame, renderer, model);
    v.display = frame.display;
  }
  v.seconds = secondsSince(t0);
  if (mutants) {
    const auto t1 = std::chrono::steady_clock::now();
    const MutantSet set = loadMutants(frameMutantsFile());
    if (progress) progress("frame: " + std::to_string(set.mutants.size()) + " mutants");
    for (const auto& m : set.mutants) v.mutants.push_back(runFrameMutant(m, s, options, model));
    v.seconds_mutants = secondsSince(t1);
  }
  return v;
}

}  // namespace pbrcheck::check
