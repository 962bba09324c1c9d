// A helper program run to completion with its output captured (issue 13: the report's plot script).
// The child is its own process group and is registered with io/exit_cleanup.h, so a signal or the
// watchdog that ends pbrcheck kills it (by pid) before the staging folder it writes into is
// removed; PR_SET_PDEATHSIG kills it if pbrcheck dies by SIGKILL. Never through a shell.
#pragma once

#include <string>
#include <vector>

namespace pbrcheck {

struct ChildOutcome {
  bool started = false;  // false: argv[0] could not be executed (exit status 127)
  int status = 0;        // as waitpid gives it
  std::string output;    // stdout and stderr, interleaved as written
};

// Runs `argv` (argv[0] looked up on the PATH when it has no slash) and waits for it.
ChildOutcome runCapturingOutput(const std::vector<std::string>& argv);

}  // namespace pbrcheck
