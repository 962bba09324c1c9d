// Where a result comes from: the pbrcheck build (version and git commit) and this process's
// invocation (command line, start time, machine). The lowest layer that needs them (a bake's
// files, a benchmark's context, a result document) reads them here.
#pragma once

#include <string>

namespace pbrcheck::util {

struct BuildInfo {
  std::string version;  // the project's version, "0.1.0"
  std::string commit;   // git commit of the build, "+changes" when the tree was dirty
};
const BuildInfo& buildInfo();
std::string versionString();  // "0.1.0 (1a2b3c4d5e6f)"

struct Invocation {
  std::string command;  // the command line, quoted the way a POSIX shell reads it back
  std::string date;     // when the process started, UTC, ISO 8601
  std::string machine;  // the host name
};
// main sets it once; before that it is empty (library tests).
void setInvocation(int argc, const char* const* argv);
const Invocation& invocation();

// One argument quoted for a POSIX shell where it holds anything but safe characters.
std::string shellQuote(const std::string& argument);

}  // namespace pbrcheck::util
