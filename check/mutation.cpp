#include "check/mutation.h"

#include <optional>

#include "gpu/shader_library.h"
#include "io/error.h"
#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::check {

std::filesystem::path shippedMutantsFile() { return gpu::shaderRoot() / "brdf/mutants.json"; }

MutantSet loadMutants(const std::filesystem::path& file) {
  const auto j = parseJsonFile(file);
  const JsonReader r(j, file.string());
  r.requireObject({"file", "about", "mutants"});
  MutantSet set;
  set.target = r["file"].string();
  const JsonReader list = r["mutants"];
  for (size_t i = 0; i < list.arraySize(); ++i) {
    const JsonReader m = list.at(i);
    m.requireObject({"id", "description", "find", "replace", "file"});
    Mutant mutant{m["id"].string(), m["description"].string(), m["find"].string(),
                  m["replace"].string(), m.has("file") ? m["file"].string() : set.target};
    if (mutant.find.empty()) m["find"].fail("must not be empty");
    for (const auto& other : set.mutants)
      if (other.id == mutant.id) m["id"].fail("duplicate mutant id \"" + mutant.id + "\"");
    set.mutants.push_back(std::move(mutant));
  }
  return set;
}

BrdfUnderTest applyMutant(const BrdfUnderTest& base, const Mutant& mutant) {
  size_t count = 0, at = std::string::npos;
  for (size_t p = base.text.find(mutant.find); p != std::string::npos;
       p = base.text.find(mutant.find, p + 1)) {
    if (count++ == 0) at = p;
  }
  if (count != 1)
    throw InputError(base.display_name + ": mutant \"" + mutant.id +
                     "\" expects its text to occur once, found " + std::to_string(count) +
                     " times: \"" + mutant.find + "\"");
  BrdfUnderTest m = base;
  m.text.replace(at, mutant.find.size(), mutant.replace);
  m.display_name = base.display_name + " [mutant " + mutant.id + "]";
  return m;
}

gpu::IncludeOptions mutantOverride(const Mutant& mutant) {
  const auto root = gpu::shaderRoot();
  const BrdfUnderTest base{mutant.file, readTextFile(root / mutant.file),
                           (root / mutant.file).parent_path()};
  const BrdfUnderTest mutated = applyMutant(base, mutant);
  gpu::IncludeOptions options;
  options.overrides[mutant.file] = {mutated.display_name, mutated.text, mutated.directory};
  return options;
}

MutantOutcome runMutant(const BrdfUnderTest& base, const Mutant& mutant, const SweepSpec& sweep,
                        const ref::BrdfModel& model) {
  MutantOutcome out;
  out.mutant = mutant;
  const BrdfUnderTest mutated = applyMutant(base, mutant);
  std::optional<BrdfKernel> kernel;
  try {
    kernel.emplace(mutated);
  } catch (const gpu::ShaderError& e) {
    out.compiled = false;
    out.compile_log = e.what();
    return out;
  }
  const BrdfComparison result = checkBrdf(*kernel, sweep, model);
  for (const auto& t : result.terms) {
    if (!t.pass()) out.caught_by.push_back(t.term);
    out.failures += t.failures;
    out.max_bound_ratio = std::max(out.max_bound_ratio, t.max_bound_ratio);
  }
  out.caught = !out.caught_by.empty();
  return out;
}

}  // namespace pbrcheck::check
