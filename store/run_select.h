// `--select EXPR`: which runs of a results store a report reads. EXPR is terms joined by commas,
// all of which must hold: FIELD=VALUE (equal), FIELD!=VALUE, FIELD~RE (a POSIX extended regular
// expression found in the field), over the fields of store::RunSummary: run_id, tool, date,
// commit, machine, gpu, driver, shard, pass (1 or 0). "gpu~zink,commit=1a2b3c4",
// "run_id~^job42\.". The empty expression selects every run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "store/results_store.h"

namespace pbrcheck::store {

class RunSelect {
 public:
  // InputError naming --select and the term for an unknown field, operator or expression.
  explicit RunSelect(const std::string& expr);
  ~RunSelect();
  RunSelect(RunSelect&&) noexcept;
  bool operator()(const RunSummary& run) const;

 private:
  struct Term;
  std::vector<std::unique_ptr<Term>> terms_;
};

}  // namespace pbrcheck::store
