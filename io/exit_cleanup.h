// Paths removed however the process ends before their owner is done with them (issue 13, items 1
// and 12): by the owner's destructor on a normal return or an exception, and by a handler of
// SIGINT, SIGTERM and SIGHUP, and by the watchdog's exit (gpu/watchdog.h), neither of which runs
// destructors. The handler uses system calls only (async-signal-safe: open, getdents64, unlinkat,
// rmdir), removes every registered path, then lets the signal end the process as it would have.
// A process killed by SIGKILL cannot clean up: OutputSet removes stale staging folders of dead
// writers instead.
#pragma once

#include <filesystem>

namespace pbrcheck {

class RemovedOnExit {
 public:
  // Registers `path` (a file or a folder; it need not exist yet). At most 64 at once.
  explicit RemovedOnExit(const std::filesystem::path& path);
  ~RemovedOnExit();  // removes the path (recursively), then unregisters it
  RemovedOnExit(const RemovedOnExit&) = delete;
  RemovedOnExit& operator=(const RemovedOnExit&) = delete;

  // Unregisters without removing: the path was renamed into place or handed on.
  void release();

 private:
  int slot_ = -1;
  std::filesystem::path path_;
};

// A child process killed (its process group, by pid) and reaped before the registered paths are
// removed: a helper that writes into a staging folder must not outlive the cleanup and write
// there again (io/child_process.h). At most 16 at once.
class ChildProcessGuard {
 public:
  ChildProcessGuard();  // claims a slot; set() the pid once forked
  ~ChildProcessGuard();
  ChildProcessGuard(const ChildProcessGuard&) = delete;
  ChildProcessGuard& operator=(const ChildProcessGuard&) = delete;
  void set(int pid) noexcept;  // 0: nothing to kill (not started yet, or reaped)

 private:
  int slot_ = -1;
};

// Kills and reaps every registered child, then removes every registered path; async-signal-safe.
void removeRegisteredPaths() noexcept;

}  // namespace pbrcheck
