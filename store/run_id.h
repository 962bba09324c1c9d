// A run's id in a results store: given (--run-id, e.g. a Slurm job's
// "$SLURM_ARRAY_JOB_ID.$SLURM_ARRAY_TASK_ID"), so that a task run again replaces its own results,
// or made up unique.
#pragma once

#include <string>

namespace pbrcheck::store {

// The date to the second, the host, the process and 32 random bits:
// "20261218T071930Z-host-123-9f3a01bc".
std::string newRunId();

// InputError naming `option` unless `id` is 1 to 128 of [A-Za-z0-9._:-].
std::string checkedRunId(const std::string& id, const std::string& option = "--run-id");

}  // namespace pbrcheck::store
