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
  // Registers `path` (a file or a folder; it need not exist yet). At most 16 at once.
  explicit RemovedOnExit(const std::filesystem::path& path);
  ~RemovedOnExit();  // removes the path (recursively) and unregisters it
  RemovedOnExit(const RemovedOnExit&) = delete;
  RemovedOnExit& operator=(const RemovedOnExit&) = delete;

  // Unregisters without removing: the path was renamed into place or handed on.
  void release();

 private:
  int slot_ = -1;
  std::filesystem::path path_;
};

// Removes every registered path now; async-signal-safe.
void removeRegisteredPaths() noexcept;

}  // namespace pbrcheck
