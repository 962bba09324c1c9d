// A result document: what one pbrcheck command produced (validate, render, render --check,
// bake), its stages and where it comes from. reports/result_json.h writes and reads it (one
// schema, versioned); the CLI prints it; the report shows it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "check/stage.h"
#include "gpu/context.h"
#include "util/provenance.h"

namespace pbrcheck::check {

struct Provenance {
  util::BuildInfo build;
  util::Invocation invocation;
  gpu::GpuInfo gpu;
};
// This build and process, on `gpu`.
Provenance currentProvenance(const gpu::GpuInfo& gpu);

struct ResultDocument {
  std::string tool;  // "pbrcheck validate", "pbrcheck render", "pbrcheck render --check", ...
  Provenance provenance;
  std::vector<StageResult> stages;
  std::vector<gpu::DebugMessage> gl_messages;  // KHR_debug messages of the run
  // A shard's result (validate --shard K/N), or the merge of `merged_shards` of them
  // (check/merge.h); neither for a run in one piece.
  std::optional<Shard> shard;
  int merged_shards = 0;

  bool pass() const;
  const StageResult* stage(std::string_view id) const;
};

}  // namespace pbrcheck::check
