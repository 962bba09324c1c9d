#include "io/output_set.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/error.h"
#include "io/exit_cleanup.h"
#include "io/files.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

// ".NAME.tmp-" (appended piece by piece: GCC 12's -Wrestrict misfires on "." + string + "...").
std::string stagingPrefix(const fs::path& dest) {
  std::string prefix(1, '.');
  prefix += dest.filename().string();
  prefix += ".tmp-";
  return prefix;
}

// Staging folders of writers that are gone (killed by SIGKILL, or by a power cut): PREFIX-PID-N
// where no process PID runs.
void removeStaleStaging(const fs::path& dest) {
  const std::string prefix = stagingPrefix(dest);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dest.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      fs::remove_all(e.path(), ec);
  }
}

// Where the previous set is put aside on a file system without RENAME_EXCHANGE.
fs::path setAsidePath(const fs::path& staging) { return staging.string() + ".old"; }

// The set into place: swapped with the previous set in one step (the previous set is then at
// `staging`), renamed where there is none, or on a file system without RENAME_EXCHANGE, the old set
// put aside at setAsidePath(staging) first.
void swapIntoPlace(const fs::path& staging, const fs::path& dest) {
  if (::rename(staging.c_str(), dest.c_str()) == 0) return;  // none, or an empty folder
  if (errno != EEXIST && errno != ENOTEMPTY)
    throw InputError(dest.string() +
                     ": cannot put the output set in place: " + std::strerror(errno));
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, dest.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS)
    throw InputError(dest.string() +
                     ": cannot put the output set in place: " + std::strerror(errno));
  // A reader may find the folder missing for a moment, never mixed.
  const fs::path old = setAsidePath(staging);
  if (::rename(dest.c_str(), old.c_str()) != 0)
    throw InputError(dest.string() +
                     ": cannot put the output set in place: " + std::strerror(errno));
  if (::rename(staging.c_str(), dest.c_str()) != 0) {
    const int error = errno;
    ::rename(old.c_str(), dest.c_str());  // the previous set back in place
    throw InputError(dest.string() +
                     ": cannot put the output set in place: " + std::strerror(error));
  }
}

}  // namespace

fs::path outputFolderPath(const std::string& given, const std::string& option) {
  if (given.empty()) throw InputError(option + ": give a folder");
  fs::path p = fs::absolute(given).lexically_normal();
  while (p.filename().empty() && p.has_relative_path()) p = p.parent_path();  // "new/", "out/."
  return p;
}

void checkOutputFolderDestination(const fs::path& dest, const std::string& given,
                                  const std::string& option) {
  std::error_code ec;
  const std::string head = given + ": " + option + ": ";
  if (!dest.has_relative_path())
    throw InputError(head + "the root folder cannot be an output folder");
  if (fs::equivalent(dest, fs::current_path(), ec))
    throw InputError(head +
                     "is the working folder: an output set replaces its folder as a whole; name a "
                     "folder in it (e.g. " +
                     option + " out)");
  const fs::path parent = dest.parent_path();
  if (!fs::is_directory(parent, ec))
    throw InputError(head + "folder " + parent.string() +
                     (fs::exists(parent, ec) ? " is not a folder" : " does not exist"));
  const fs::file_status st = fs::symlink_status(dest, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw InputError(head + "exists and is not a folder (" +
                     (fs::is_symlink(st) ? "a symbolic link" : "a file") + "); not replaced");
  if (!fs::is_empty(dest, ec) && !fs::exists(dest / kMarkerFile, ec))
    throw InputError(head + "the folder exists and was not written by pbrcheck (it has no " +
                     kMarkerFile + "); not replaced: give a new or an empty folder");
}

OutputSet::OutputSet(const std::string& given, std::string option, std::string writer)
    : given_(given), option_(std::move(option)), writer_(std::move(writer)) {
  destination_ = outputFolderPath(given, option_);
  checkOutputFolderDestination(destination_, given_, option_);
  removeStaleStaging(destination_);
  static std::atomic<int> serial{0};
  staging_ =
      destination_.parent_path() /
      (stagingPrefix(destination_) + std::to_string(::getpid()) + "-" + std::to_string(serial++));
  cleanup_ = std::make_unique<RemovedOnExit>(staging_);
  std::error_code ec;
  if (!fs::create_directory(staging_, ec))
    throw InputError(given_ + ": " + option_ + ": cannot write in " +
                     destination_.parent_path().string() + ": " +
                     (ec ? ec.message() : std::string("the staging folder exists")));
}

OutputSet::~OutputSet() = default;  // cleanup_ removes the staging folder (or the old set)

fs::path OutputSet::committed(const fs::path& staged) const {
  return destination_ / staged.lexically_relative(staging_);
}

void OutputSet::commit() {
  if (committed_) return;
  // The writer only, no pid or time: two runs of the same inputs stay byte-identical.
  writeFileAtomic(staging_ / kMarkerFile, "{\"writer\": \"" + writer_ + "\"}\n");
  const RemovedOnExit set_aside(setAsidePath(staging_));  // registered before it can exist
  swapIntoPlace(staging_, destination_);
  committed_ = true;
  cleanup_.reset();  // removes the staging path: the previous set now, or nothing
}  // set_aside's removal: the previous set where it was put aside, or nothing

}  // namespace pbrcheck
