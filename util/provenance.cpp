#include "util/provenance.h"

#include <unistd.h>

#include <ctime>

#include "util/version.h"

namespace pbrcheck::util {
namespace {

Invocation& current() {
  static Invocation invocation;
  return invocation;
}

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

}  // namespace

const BuildInfo& buildInfo() {
  static const BuildInfo info{kPbrcheckVersion, kPbrcheckCommit};
  return info;
}

std::string versionString() { return buildInfo().version + " (" + buildInfo().commit + ")"; }

std::string shellQuote(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789-_./=:,+@%") == std::string::npos)
    return a;
  std::string q(1, '\'');
  for (char c : a) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

void setInvocation(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i) line.push_back(' ');
    line.append(shellQuote(i == 0 ? std::string("pbrcheck") : std::string(argv[i])));
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  current() = {line, date, hostName()};
}

const Invocation& invocation() { return current(); }

}  // namespace pbrcheck::util
