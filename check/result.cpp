#include "check/result.h"

namespace pbrcheck::check {

Provenance currentProvenance(const gpu::GpuInfo& gpu) {
  return {util::buildInfo(), util::invocation(), gpu};
}

bool ResultDocument::pass() const {
  for (const auto& s : stages)
    if (!s.pass()) return false;
  return true;
}

const StageResult* ResultDocument::stage(std::string_view id) const {
  for (const auto& s : stages)
    if (s.id == id) return &s;
  return nullptr;
}

}  // namespace pbrcheck::check
