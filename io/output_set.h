// An output folder that is written as a whole (issue 13, item 1). Each file of a result set is
// already written atomically (io/files.h); the set is not, unless it is staged: every file goes
// into a hidden folder beside the destination, PARENT/.NAME.tmp-PID-N, and commit() swaps it
// into place in one step (renameat2 with RENAME_EXCHANGE where the destination exists, rename
// where it does not), then removes the previous set. A reader of the destination sees the old
// set or the new one, never a mix; a failure, a full disk or a signal before commit() leaves the
// destination as it was. Two writers to one folder both succeed, and the folder holds the set of
// the one that committed last, whole.
//
// A folder is replaced only when pbrcheck wrote it: commit() writes a marker file, kMarkerFile,
// into the set, and a destination that exists, is not empty and has no marker is refused (exit
// 2) before any work.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace pbrcheck {

class RemovedOnExit;

inline constexpr const char* kMarkerFile = ".pbrcheck-output";

// A destination as given on the command line: "new/", "out/." and "." name the same folders as
// "new", "out" and the working folder. InputError naming `option` for an empty path.
std::filesystem::path outputFolderPath(const std::string& given, const std::string& option);

// InputError naming `option` and the folder when `dest` cannot take a set: its parent is missing
// or not a folder, it is a file, or it is a folder with other files and no marker. The working
// folder itself cannot be swapped away: "." is refused with a reason.
void checkOutputFolderDestination(const std::filesystem::path& dest, const std::string& given,
                                  const std::string& option);

class OutputSet {
 public:
  // Checks the destination (as checkOutputFolderDestination) and makes the empty staging folder.
  // `writer` goes into the marker ("pbrcheck render"), its only content.
  OutputSet(const std::string& given, std::string option, std::string writer);
  ~OutputSet();  // removes the staging folder unless committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }
  // Where a file written under staging() is once committed.
  std::filesystem::path committed(const std::filesystem::path& staged) const;

  // Writes the marker and swaps the set into place. InputError naming the folder on failure; the
  // destination is then as it was.
  void commit();

 private:
  std::filesystem::path destination_, staging_;
  std::string given_, option_, writer_;
  bool committed_ = false;
  std::unique_ptr<RemovedOnExit> cleanup_;  // the staging folder, on every way out
};

}  // namespace pbrcheck
