// The results `pbrcheck report` reads: one result set per argument, a folder (searched one level
// deep) or a single file, each JSON file recognised by its content:
//   validate.json (validate --out DIR, or --json)   {"tool": "pbrcheck validate", ...}
//   render.json (+ check.json, frame.png, error.png) {"tool": "pbrcheck render", ...}
//   bake.json (+ dfg.exr, prefiltered_N.exr)         {"tool": "pbrcheck bake", ...}
//   Google Benchmark JSON (bench --out FILE)          {"context": ..., "benchmarks": [...]}
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace pbrcheck::reports {

struct ResultFile {
  std::filesystem::path file;  // the JSON file; its folder holds the images it names
  nlohmann::json doc;
};

struct ResultSet {
  std::string label;  // the argument as given
  std::optional<ResultFile> validate, render, render_check, bake, bench;
  // GPU strings of whichever result has them (validate, render, bake, then the bench context).
  nlohmann::json gpu() const;
  std::string pbrcheck() const;  // the pbrcheck version and commit that wrote the results
};

// InputError naming the path: missing, unreadable, malformed JSON, or holding no result.
ResultSet loadResultSet(const std::filesystem::path& path);

}  // namespace pbrcheck::reports
