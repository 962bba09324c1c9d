#include "reports/report_inputs.h"

#include <algorithm>
#include <functional>
#include <vector>

#include "io/error.h"
#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

enum class Kind { kNone, kValidate, kRender, kRenderCheck, kBake, kBench };

Kind kindOf(const json& doc) {
  if (!doc.is_object()) return Kind::kNone;
  if (doc.contains("tool") && doc["tool"].is_string()) {
    const std::string tool = doc["tool"];
    if (tool == "pbrcheck validate") return Kind::kValidate;
    if (tool == "pbrcheck render") return Kind::kRender;
    if (tool == "pbrcheck bake") return Kind::kBake;
  }
  if (doc.contains("context") && doc.contains("benchmarks") && doc["benchmarks"].is_array())
    return Kind::kBench;
  // render --check's check.json: {"pixels", "background", "rows", "pass"}
  if (doc.contains("rows") && doc.contains("pixels") && doc.contains("pass"))
    return Kind::kRenderCheck;
  return Kind::kNone;
}

json parseFile(const fs::path& file) {
  const std::string text = readTextFile(file);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number beyond any double
    throw InputError(file.string() + ": not JSON: " + e.what());
  }
}

// --- The structure the report reads --------------------------------------------------------
//
// The report reads a result's values without checking for them (a key it reads must be there:
// nlohmann's const operator[] on an absent key is undefined behaviour, and so is an array index
// beyond the end). Each result is therefore checked for those keys when it is read, and a file
// that lacks one is bad input, named with the JSON path.

JsonReader object(const JsonReader& r) {
  if (!r.json().is_object()) r.fail("expected an object");
  return r;
}

// An array of objects, each passed to `each`.
void objects(const JsonReader& r, const std::function<void(const JsonReader&)>& each = {}) {
  const size_t n = r.arraySize();
  for (size_t i = 0; i < n; ++i) {
    const JsonReader e = object(r.at(i));
    if (each) each(e);
  }
}

// Keys that must be there, of any type.
void present(const JsonReader& r, std::initializer_list<const char*> keys) {
  for (const char* key : keys) r[key];  // fails where the key is absent
}

void strings(const JsonReader& r, std::initializer_list<const char*> keys) {
  for (const char* key : keys) r[key].string();
}

// {"list": [{"caught_by": ["D", ...], ...}, ...], ...}, where it is an object at all.
void checkMutants(const JsonReader& m) {
  if (!m.json().is_object()) return;
  objects(m["list"], [](const JsonReader& e) {
    const JsonReader by = e["caught_by"];
    for (size_t i = 0; i < by.arraySize(); ++i) by.at(i).string();
  });
}

// A term's error profile: "bins" values in each of its arrays.
void checkProfile(const JsonReader& p) {
  object(p);
  const int64_t bins = p.has("bins") ? p["bins"].integer(0, 1 << 20) : 0;
  for (const char* key : {"values", "max_error_over_tolerance"})
    if (bins > 0 && static_cast<int64_t>(p[key].arraySize()) < bins)
      p[key].fail("expected " + std::to_string(bins) + " values (bins), got " +
                  std::to_string(p[key].arraySize()));
}

void checkValidate(const JsonReader& v) {
  objects(v["terms"], [](const JsonReader& t) {
    for (const char* key : {"by_roughness", "by_NoV"})
      if (t.has(key)) checkProfile(t[key]);
  });
  object(v["sweep"]);
  object(v["tolerance"]);
  present(v, {"model"});
  const JsonReader images = object(v["images"]);  // {} for validate --json (take() adds it)
  if (images.has("dfg")) strings(object(images["dfg"]), {"gpu", "reference", "error"});
  if (images.has("prefiltered")) {
    objects(images["prefiltered"], [](const JsonReader& p) {
      objects(p["levels"], [](const JsonReader& l) { strings(l, {"image"}); });
    });
    present(v, {"ibl"});  // each level is captioned with the IBL checks of its environment
  }
  if (images.has("frame")) {
    strings(object(images["frame"]), {"gpu", "reference", "error"});
    present(v, {"frame"});
  }
  if (v.has("mutants")) checkMutants(v["mutants"]);
  if (v.has("ibl")) {
    const JsonReader ibl = object(v["ibl"]);
    objects(ibl["equivalence"], [](const JsonReader& e) {
      present(e, {"bake", "lookups", "lookups_compensated"});
    });
    objects(ibl["accuracy"], [](const JsonReader& a) {
      if (a.has("prefiltered"))
        objects(a["prefiltered"], [](const JsonReader& l) { present(l, {"relative_error"}); });
    });
    for (const char* key : {"accuracy_checks", "split_sum", "furnace"}) objects(ibl[key]);
    present(ibl, {"equivalence_bake", "accuracy_bake"});
    if (ibl.has("mutants")) checkMutants(ibl["mutants"]);
  }
  if (v.has("frame")) {
    const JsonReader frame = object(v["frame"]);
    present(object(frame["check"]), {"rows"});
    if (frame.has("mutants")) checkMutants(frame["mutants"]);
  }
}

void checkStructure(Kind kind, const json& doc, const fs::path& file) {
  const JsonReader r(doc, file.string());
  switch (kind) {
    case Kind::kValidate:
      return checkValidate(r);
    case Kind::kRender:
      return present(r, {"timing_ms", "scene"});
    case Kind::kBake:
      object(r["params"])["level_roughness"].arraySize();
      return present(r, {"timing_ms"});
    case Kind::kBench:        // read by bench::parseBenchmarkJson, which checks what it reads
    case Kind::kRenderCheck:  // "rows", which identifies it
    case Kind::kNone:
      return;
  }
}

void take(ResultSet& set, const fs::path& file, json doc, bool explicit_file) {
  auto put = [&](std::optional<ResultFile>& slot, const char* what) {
    if (slot)
      throw InputError(file.string() + ": a second " + what + " result in " + set.label +
                       " (the first is " + slot->file.string() + "); give each run its own folder");
    slot = ResultFile{file, std::move(doc)};
  };
  const Kind kind = kindOf(doc);
  // validate --json writes no images (validate --out does): none to show.
  if (kind == Kind::kValidate && !doc.contains("images")) doc["images"] = json::object();
  checkStructure(kind, doc, file);
  switch (kind) {
    case Kind::kValidate:
      return put(set.validate, "validate");
    case Kind::kRender:
      return put(set.render, "render");
    case Kind::kRenderCheck:
      return put(set.render_check, "render --check");
    case Kind::kBake:
      return put(set.bake, "bake");
    case Kind::kBench:
      return put(set.bench, "bench");
    case Kind::kNone:
      if (explicit_file)
        throw InputError(file.string() +
                         ": not a pbrcheck result (validate, render, bake or bench JSON)");
  }
}

}  // namespace

json ResultSet::gpu() const {
  for (const auto* r : {&validate, &render, &bake})
    if (*r && (*r)->doc.contains("gpu")) return (*r)->doc["gpu"];
  if (bench && bench->doc["context"].is_object()) {
    const json& c = bench->doc["context"];
    json g = json::object();
    for (const auto& [from, to] : std::vector<std::pair<const char*, const char*>>{
             {"gl_renderer", "renderer"}, {"gl_version", "version"}, {"egl_platform", "platform"}})
      if (c.contains(from)) g[to] = c[from];
    return g;
  }
  return json::object();
}

std::string ResultSet::pbrcheck() const {
  for (const auto* r : {&validate, &render, &bake})
    if (*r && (*r)->doc.contains("pbrcheck") && (*r)->doc["pbrcheck"].is_string())
      return (*r)->doc["pbrcheck"];
  return "";
}

ResultSet loadResultSet(const fs::path& path) {
  ResultSet set;
  set.label = path.string();
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    take(set, path, parseFile(path), true);
    return set;
  }
  if (!fs::is_directory(path, ec)) throw InputError(path.string() + ": no such file or folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(path, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    if (e.is_directory())
      for (const auto& f : fs::directory_iterator(e.path(), ec))
        if (f.is_regular_file() && f.path().extension() == ".json") files.push_back(f.path());
  }
  if (ec) throw InputError(path.string() + ": cannot list: " + ec.message());
  std::sort(files.begin(), files.end());  // the same order on every file system
  for (const auto& f : files) {
    json doc;
    try {
      doc = parseFile(f);
    } catch (const InputError&) {
      if (f.filename() == "validate.json" || f.filename() == "render.json" ||
          f.filename() == "bake.json" || f.filename() == "bench.json")
        throw;   // a result by its name that does not parse
      continue;  // some other file
    }
    take(set, f, std::move(doc), false);
  }
  if (!set.validate && !set.render && !set.bake && !set.bench)
    throw InputError(path.string() +
                     ": holds no pbrcheck result (validate --out, render -o, bake -o or bench "
                     "--out JSON)");
  return set;
}

}  // namespace pbrcheck::reports
