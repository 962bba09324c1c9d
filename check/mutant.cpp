#include "check/mutant.h"

#include "gpu/shader_library.h"
#include "io/error.h"
#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::check {

MutantSet loadMutants(const std::filesystem::path& file) {
  const auto j = parseJsonFile(file);
  const JsonReader r(j, file.string());
  r.requireObject({"file", "about", "mutants"});
  MutantSet set;
  set.target = r["file"].string();
  const JsonReader list = r["mutants"];
  for (size_t i = 0; i < list.arraySize(); ++i) {
    const JsonReader m = list.at(i);
    m.requireObject({"id", "description", "find", "replace", "file", "kind"});
    Mutant mutant{m["id"].string(), m["description"].string(), m["find"].string(),
                  m["replace"].string(), m.has("file") ? m["file"].string() : set.target};
    if (m.has("kind")) {
      mutant.kind = m["kind"].string();
      if (mutant.kind != "gross" && mutant.kind != "systematic")
        m["kind"].fail("must be \"gross\" or \"systematic\"");
    }
    if (mutant.find.empty()) m["find"].fail("must not be empty");
    for (const auto& other : set.mutants)
      if (other.id == mutant.id) m["id"].fail("duplicate mutant id \"" + mutant.id + "\"");
    set.mutants.push_back(std::move(mutant));
  }
  return set;
}

gpu::SourceOverride applyMutant(const gpu::SourceOverride& base, const Mutant& mutant) {
  size_t count = 0, at = std::string::npos;
  for (size_t p = base.text.find(mutant.find); p != std::string::npos;
       p = base.text.find(mutant.find, p + 1)) {
    if (count++ == 0) at = p;
  }
  if (count != 1)
    throw InputError(base.display_name + ": mutant \"" + mutant.id +
                     "\" expects its text to occur once, found " + std::to_string(count) +
                     " times: \"" + mutant.find + "\"");
  gpu::SourceOverride m = base;
  m.text.replace(at, mutant.find.size(), mutant.replace);
  m.display_name = base.display_name + " [mutant " + mutant.id + "]";
  return m;
}

gpu::IncludeOptions mutantOverride(const Mutant& mutant) {
  const auto root = gpu::shaderRoot();
  const gpu::SourceOverride base{mutant.file, readTextFile(root / mutant.file),
                                 (root / mutant.file).parent_path()};
  gpu::IncludeOptions options;
  options.overrides[mutant.file] = applyMutant(base, mutant);
  return options;
}

}  // namespace pbrcheck::check
