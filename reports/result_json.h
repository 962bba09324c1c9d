// The result schema: a check::ResultDocument as JSON, written and read here and nowhere else.
//
//   {"schema": "pbrcheck-result", "schema_version": 3, "tool": "pbrcheck validate", "pass": true,
//    "provenance": {"pbrcheck": {"version", "commit"}, "command", "date", "machine",
//                   "gpu": {"platform", "renderer", "vendor", "version", "glsl_version",
//                           "driver"}},
//    "stages": [{"id", "title", "pass", "closest", "parameters", "rows": [...],
//                "measurements": [...], "mutants": {"total", "caught", "list": [...]},
//                "images": [...], "tables": [...], "timing": {"seconds", "phases"}}],
//    "gl_debug_messages": [...]}
// and in a shard's result "shard": "K/N" with each stage's "shard" record and, for the split BRDF
// sweep, its "partials" (check/merge.h), or in a merge's "merged_shards": N.
//
// Numbers that JSON cannot hold are the strings "inf", "-inf" and "nan". The reader is strict
// (io/json_reader.h: every error names the file and the JSON path) and takes what the writer
// writes and nothing else: every verdict it reads must agree with the numbers beside it. A
// result of the previous schema (version 1, the files of pbrcheck before it had one) is refused
// with a message that says so. docs/RESULTS.md describes every field.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "check/result.h"

namespace pbrcheck::reports {

inline constexpr const char* kResultSchema = "pbrcheck-result";
inline constexpr int kResultSchemaVersion = 3;
// Version 3 added a shard's parts ("shard", a stage's "shard" and "partials") and a merge's
// "merged_shards"; a version 2 document reads as it did.
inline constexpr int kOldestReadableSchemaVersion = 2;

nlohmann::json toJson(const check::ResultDocument& document);
nlohmann::json toJson(const check::StageResult& stage);

// InputError naming `file` and the JSON path for anything the writer would not have written.
check::ResultDocument readResultDocument(const nlohmann::json& json, const std::string& file);

// Whether `json` is a result document of any schema version (it names a pbrcheck tool).
bool isResultDocument(const nlohmann::json& json);

}  // namespace pbrcheck::reports
