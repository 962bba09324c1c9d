#include "reports/report_inputs.h"

#include <algorithm>

#include "io/error.h"
#include "io/files.h"
#include "reports/result_json.h"

namespace pbrcheck::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json parseFile(const fs::path& file) {
  const std::string text = readTextFile(file);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number beyond any double
    throw InputError(file.string() + ": not JSON: " + e.what());
  }
}

bool isBenchmarkJson(const json& doc) {
  return doc.is_object() && doc.contains("context") && doc.contains("benchmarks") &&
         doc["benchmarks"].is_array();
}

BenchFile readBench(const fs::path& file, const json& doc) {
  BenchFile b{file, {}, bench::parseBenchmarkJson(doc.dump(), file.string())};
  if (doc["context"].is_object())
    for (const auto& [key, value] : doc["context"].items())
      b.context[key] = value.is_string() ? value.get<std::string>() : value.dump();
  return b;
}

template <class T>
void put(std::optional<T>& slot, T value, const ResultSet& set, const char* what) {
  if (slot)
    throw InputError(value.file.string() + ": a second " + what + " result in " + set.label +
                     " (the first is " + slot->file.string() + "); give each run its own folder");
  slot = std::move(value);
}

// Takes `doc` into the set; false where it is no result (and `explicit_file` did not name it).
void take(ResultSet& set, const fs::path& file, const json& doc, bool explicit_file) {
  if (isBenchmarkJson(doc)) return put(set.bench, readBench(file, doc), set, "bench");
  if (!isResultDocument(doc)) {
    if (explicit_file)
      throw InputError(file.string() +
                       ": not a pbrcheck result (validate, render, bake or bench JSON)");
    return;
  }
  ResultFile r{file, readResultDocument(doc, file.string())};
  const std::string tool = r.doc.tool;
  if (tool == "pbrcheck validate") return put(set.validate, std::move(r), set, "validate");
  if (tool == "pbrcheck render") return put(set.render, std::move(r), set, "render");
  if (tool == "pbrcheck render --check")
    return put(set.render_check, std::move(r), set, "render --check");
  if (tool == "pbrcheck bake") return put(set.bake, std::move(r), set, "bake");
  throw InputError(file.string() + ": /tool: a result of \"" + tool +
                   "\", which pbrcheck report does not know");
}

// A result file: a regular file named *.json; one that stat cannot follow (a symbolic link loop,
// a dangling link) is named with the reason.
bool isJsonFile(const fs::directory_entry& e) {
  if (e.path().extension() != ".json") return false;
  std::error_code ec;
  if (e.is_regular_file(ec)) return true;
  if (ec) throw InputError(e.path().string() + ": cannot read: " + ec.message());
  return false;
}

std::vector<fs::path> jsonFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec, sub;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (isJsonFile(e)) files.push_back(e.path());
    if (e.is_directory(sub))
      for (const auto& f : fs::directory_iterator(e.path(), sub))
        if (isJsonFile(f)) files.push_back(f.path());
  }
  if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
  std::sort(files.begin(), files.end());  // the same order on every file system
  return files;
}

}  // namespace

std::vector<const ResultFile*> ResultSet::documents() const {
  std::vector<const ResultFile*> out;
  for (const auto* r : {&validate, &render, &render_check, &bake})
    if (*r) out.push_back(&**r);
  return out;
}

check::Provenance ResultSet::provenance() const {
  if (const auto docs = documents(); !docs.empty()) return docs.front()->doc.provenance;
  check::Provenance p;
  if (bench) {
    auto get = [&](const char* key) {
      const auto it = bench->context.find(key);
      return it == bench->context.end() ? std::string() : it->second;
    };
    p.gpu = {get("egl_platform"), get("gl_renderer"), get("gl_vendor"), get("gl_version"), "",
             get("egl_driver")};
    p.build.version = get("pbrcheck");
    p.invocation = {get("command"), get("date"), get("machine")};
  }
  if (!stored_bench.empty()) {
    const store::BenchRecord& r = stored_bench.front();
    p.gpu.renderer = r.gpu, p.gpu.driver = r.driver, p.build.commit = r.commit;
    p.invocation.date = r.date;
  }
  return p;
}

ResultSet loadResultSet(const fs::path& path) {
  ResultSet set;
  set.label = path.string();
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    take(set, path, parseFile(path), true);
    return set;
  }
  if (!fs::is_directory(path, ec)) {
    if (!fs::exists(fs::symlink_status(path, ec)))
      throw InputError(path.string() + ": no such file or folder");
    requireRegularFile(path);  // says what it is instead: a FIFO, a device, a symbolic link loop
  }
  for (const auto& f : jsonFiles(path)) {
    json doc;
    try {
      doc = parseFile(f);
    } catch (const InputError&) {
      const std::string name = f.filename().string();
      if (name == "validate.json" || name == "render.json" || name == "check.json" ||
          name == "bake.json" || name == "bench.json")
        throw;   // a result by its name that does not parse
      continue;  // some other file
    }
    take(set, f, doc, false);
  }
  if (!set.validate && !set.render && !set.bake && !set.bench && !set.render_check)
    throw InputError(path.string() +
                     ": holds no pbrcheck result (validate --out, render -o, bake -o or bench "
                     "--out JSON)");
  return set;
}

}  // namespace pbrcheck::reports
