#include "store/run_id.h"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>

#include "io/error.h"

namespace pbrcheck::store {

std::string newRunId() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y%m%dT%H%M%SZ", &tm);
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  std::string h;
  for (const char* p = host; *p && h.size() < 32; ++p)
    h += std::isalnum(static_cast<unsigned char>(*p)) || *p == '.' || *p == '-' ? *p : '_';
  char random[16];
  std::snprintf(random, sizeof random, "%08x", static_cast<unsigned>(std::random_device{}()));
  return std::string(date) + "-" + h + "-" + std::to_string(::getpid()) + "-" + random;
}

std::string checkedRunId(const std::string& id, const std::string& option) {
  const bool ok = !id.empty() && id.size() <= 128 && [&] {
    for (unsigned char c : id)
      if (!std::isalnum(c) && c != '.' && c != '_' && c != ':' && c != '-') return false;
    return true;
  }();
  if (!ok)
    throw InputError(option + " " + id +
                     ": a run id is 1 to 128 letters, digits and . _ : - (e.g. job 42.7)");
  return id;
}

}  // namespace pbrcheck::store
