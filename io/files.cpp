#include "io/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/error.h"
#include "io/exit_cleanup.h"

namespace pbrcheck {

void requireRegularFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) throw InputError(path.string() + ": cannot read: " + ec.message());
  const char* what = nullptr;
  switch (st.type()) {
    case fs::file_type::regular:
      return;
    case fs::file_type::directory:
      what = "is a directory";
      break;
    case fs::file_type::fifo:
      what = "is a FIFO (named pipe), not a regular file";
      break;
    case fs::file_type::character:
      what = "is a character device, not a regular file";
      break;
    case fs::file_type::block:
      what = "is a block device, not a regular file";
      break;
    case fs::file_type::socket:
      what = "is a socket, not a regular file";
      break;
    default:
      what = "is not a regular file";
  }
  throw InputError(path.string() + ": cannot read: " + what);
}

std::string readTextFile(const std::filesystem::path& path, uintmax_t max_bytes) {
  requireRegularFile(path);
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(path.string() + ": cannot read: " + std::to_string(size) +
                     " bytes, more than the " + std::to_string(max_bytes >> 20) +
                     " MB a text input may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": cannot read: I/O error");
  std::string text = ss.str();
  if (text.size() > max_bytes)  // it grew while read
    throw InputError(path.string() + ": cannot read: more than the " +
                     std::to_string(max_bytes >> 20) + " MB a text input may have");
  return text;
}

namespace {

bool writeAll(int fd, std::string_view content) {
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

// The content goes to a file with no name (O_TMPFILE) in the destination's folder, is synced,
// then linked under a temporary name and renamed over the destination: a process killed while
// writing leaves nothing behind, one killed after leaves the complete file. Where the file system
// has no O_TMPFILE, a named temporary file beside the destination stands in. The temporary name
// is registered for removal (io/exit_cleanup.h): a SIGTERM between link and rename leaves nothing.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  RemovedOnExit named(tmp);
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(path.string() + ": cannot write: " + what + ": " + reason);
  };
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  const bool unnamed = fd >= 0;
  if (!unnamed) fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail("create");
  if (!writeAll(fd, content)) {
    ::close(fd);
    fail("write");
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("fsync");
  }
  if (unnamed) {
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      ::close(fd);
      fail("link");
    }
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
  named.release();  // the name is the destination's now
}

}  // namespace pbrcheck
