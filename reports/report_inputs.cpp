#include "reports/report_inputs.h"

#include <algorithm>
#include <vector>

#include "io/error.h"
#include "io/files.h"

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
  } catch (const json::parse_error& e) {
    throw InputError(file.string() + ": not JSON: " + e.what());
  }
}

void take(ResultSet& set, const fs::path& file, json doc, bool explicit_file) {
  auto put = [&](std::optional<ResultFile>& slot, const char* what) {
    if (slot)
      throw InputError(file.string() + ": a second " + what + " result in " + set.label +
                       " (the first is " + slot->file.string() + "); give each run its own folder");
    slot = ResultFile{file, std::move(doc)};
  };
  switch (kindOf(doc)) {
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
