#include "io/exit_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace pbrcheck {
namespace {

constexpr int kSlots = 64;       // paths
constexpr int kChildSlots = 16;  // child processes
constexpr size_t kPathMax = 4096;

// A slot is written while `used` is false and published by setting it; the handler reads only
// published slots.
struct Slot {
  std::atomic<bool> used{false};
  char path[kPathMax] = {};
};
Slot g_slots[kSlots];
std::mutex g_claim;  // between registering threads; the handler takes no lock

// Child pids: -1 a free slot, 0 claimed with nothing to kill.
std::atomic<int> g_children[kChildSlots] = {-1, -1, -1, -1, -1, -1, -1, -1,
                                            -1, -1, -1, -1, -1, -1, -1, -1};

void killRegisteredChildren() noexcept {
  for (std::atomic<int>& c : g_children) {
    const int pid = c.load(std::memory_order_acquire);
    if (pid <= 0) continue;
    ::kill(-pid, SIGKILL);  // its process group (io/child_process.cpp makes one)
    ::kill(pid, SIGKILL);   // in case it is killed before it made the group
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
}

struct LinuxDirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];  // NUL-terminated, as long as d_reclen allows
};

// Removes the entries of the folder open as `dir`, depth first, with system calls only. The
// staging folders are two or three levels deep; deeper than 16 is left.
void removeContents(int dir, int depth) noexcept {
  if (depth > 16) return;
  alignas(LinuxDirent64) char buffer[2048];
  // Passes over the folder until one removes nothing (removing entries while reading may skip
  // some); "." and ".." are always there, so an empty read does not end it.
  for (bool removed = true; removed;) {
    removed = false;
    ::lseek(dir, 0, SEEK_SET);
    for (long n; (n = ::syscall(SYS_getdents64, dir, buffer, sizeof buffer)) > 0;) {
      for (long at = 0; at < n;) {
        const auto* e = reinterpret_cast<const LinuxDirent64*>(buffer + at);
        at += e->d_reclen;
        if (std::strcmp(e->d_name, ".") == 0 || std::strcmp(e->d_name, "..") == 0) continue;
        if (::unlinkat(dir, e->d_name, 0) == 0) {
          removed = true;
          continue;
        }
        const int sub = ::openat(dir, e->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub < 0) continue;
        removeContents(sub, depth + 1);
        ::close(sub);
        removed |= ::unlinkat(dir, e->d_name, AT_REMOVEDIR) == 0;
      }
    }
  }
}

void removePath(const char* path) noexcept {
  if (::unlink(path) == 0) return;
  const int dir = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir < 0) return;
  removeContents(dir, 0);
  ::close(dir);
  ::rmdir(path);
}

void onSignal(int sig) {
  removeRegisteredPaths();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      ::sigaction(sig, nullptr, &old);
      if (old.sa_handler == SIG_IGN) continue;  // e.g. under nohup: keep ignoring it
      struct sigaction sa {};
      sa.sa_handler = onSignal;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

}  // namespace

void removeRegisteredPaths() noexcept {
  killRegisteredChildren();
  for (Slot& s : g_slots)
    if (s.used.load(std::memory_order_acquire)) removePath(s.path);
}

RemovedOnExit::RemovedOnExit(const std::filesystem::path& path) : path_(path) {
  const std::string text = path.string();
  if (text.size() >= kPathMax) throw std::length_error("RemovedOnExit: path too long: " + text);
  installHandlers();
  std::lock_guard lock(g_claim);
  for (int i = 0; i < kSlots; ++i)
    if (!g_slots[i].used.load(std::memory_order_relaxed)) {
      std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
      g_slots[i].used.store(true, std::memory_order_release);
      slot_ = i;
      return;
    }
  throw std::length_error("RemovedOnExit: more than 64 paths at once");
}

void RemovedOnExit::release() {
  if (slot_ < 0) return;
  g_slots[slot_].used.store(false, std::memory_order_release);
  slot_ = -1;
}

// Removed while still registered: a signal that comes during the removal finishes it (released
// first, a SIGTERM in remove_all would leave the rest of the folder behind).
RemovedOnExit::~RemovedOnExit() {
  if (slot_ < 0) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
  release();
}

ChildProcessGuard::ChildProcessGuard() {
  installHandlers();
  for (int i = 0; i < kChildSlots; ++i) {
    int expected = -1;
    if (g_children[i].compare_exchange_strong(expected, 0)) {
      slot_ = i;
      return;
    }
  }
  throw std::length_error("ChildProcessGuard: more than 16 children at once");
}

void ChildProcessGuard::set(int pid) noexcept {
  g_children[slot_].store(pid, std::memory_order_release);
}

ChildProcessGuard::~ChildProcessGuard() { g_children[slot_].store(-1, std::memory_order_release); }

}  // namespace pbrcheck
