#include "gpu/watchdog.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "io/error.h"
#include "io/exit_cleanup.h"

namespace pbrcheck::gpu {
namespace {

using Clock = std::chrono::steady_clock;

struct Armed {
  std::string what;
  Clock::time_point deadline;
};

// One thread for the process, started at the first scope; it sleeps until the earliest deadline.
class Watchdog {
 public:
  static Watchdog& get() {
    static Watchdog* w = new Watchdog;  // never destroyed: the thread outlives static destructors
    return *w;
  }

  unsigned long long arm(std::string what, double seconds) {
    std::lock_guard lock(mutex_);
    const auto id = ++next_;
    armed_[id] = {std::move(what), Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(seconds))};
    limit_[id] = seconds;
    if (!thread_) thread_.emplace([this] { run(); });
    wake_.notify_one();
    return id;
  }

  void disarm(unsigned long long id) {
    std::lock_guard lock(mutex_);
    armed_.erase(id);
    limit_.erase(id);
  }

 private:
  [[noreturn]] void expire(const Armed& a, double seconds) {
    std::fprintf(stderr,
                 "pbrcheck: %s: the shader did not finish within %g s (--shader-timeout, "
                 "PBRCHECK_SHADER_TIMEOUT): a loop that never ends? stopped\n",
                 a.what.c_str(), seconds);
    std::fflush(stderr);
    removeRegisteredPaths();  // staging folders and temporary files (io/exit_cleanup.h)
    ::_exit(2);
  }

  void run() {
    std::unique_lock lock(mutex_);
    for (;;) {
      if (armed_.empty()) {
        wake_.wait(lock);
        continue;
      }
      auto first = armed_.begin();
      for (auto it = armed_.begin(); it != armed_.end(); ++it)
        if (it->second.deadline < first->second.deadline) first = it;
      if (Clock::now() >= first->second.deadline) expire(first->second, limit_[first->first]);
      wake_.wait_until(lock, first->second.deadline);
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<unsigned long long, Armed> armed_;
  std::map<unsigned long long, double> limit_;
  unsigned long long next_ = 0;
  std::optional<std::thread> thread_;
};

std::optional<double>& configured() {
  static std::optional<double> seconds;
  return seconds;
}

}  // namespace

double parseShaderTimeout(const std::string& text, const std::string& source) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double s = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0' || std::isnan(s))
    throw InputError(source + ": '" + text +
                     "' is not a number of seconds (e.g. 120; 0 or inf for no limit)");
  if (s < 0.0)
    throw InputError(source + ": " + text +
                     " is negative: the limit is a number of seconds, 0 or more (0 or inf for no "
                     "limit)");
  return s;
}

void setShaderTimeout(double seconds) { configured() = seconds; }

double shaderTimeout() {
  if (configured()) return *configured();
  if (const char* env = std::getenv("PBRCHECK_SHADER_TIMEOUT"); env && *env)
    return parseShaderTimeout(env, "PBRCHECK_SHADER_TIMEOUT");
  return kDefaultShaderTimeout;
}

WatchdogScope::WatchdogScope(std::string what) : id_(0) {
  const double limit = shaderTimeout();
  if (limit > 0.0 && limit < kNoLimitFrom) id_ = Watchdog::get().arm(std::move(what), limit);
}

WatchdogScope::~WatchdogScope() {
  if (id_) Watchdog::get().disarm(id_);
}

}  // namespace pbrcheck::gpu
