// Shared by the libFuzzer targets in fuzz/: a scratch folder per process, files written into it,
// and the rule every target follows: pbrcheck's InputError is the expected answer to a bad input,
// anything else (another exception, a crash, a sanitizer report) is a bug and ends the run.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "io/error.h"

namespace pbrcheck::fuzz {

// The fuzzer's bytes as a string.
inline std::string bytes(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A folder of this process's own under the temporary directory, removed when the process exits,
// so that fuzzers running side by side (ctest -j) share nothing.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("pbrcheck_fuzz_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return dir;
}

inline void writeFile(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

// A property of pbrcheck that the input broke: printed, then the run stops with this input saved.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

// Runs `f`; an InputError is the expected answer to a bad input. Returns whether `f` accepted it.
template <typename F>
bool acceptsOrInputError(F&& f) {
  try {
    f();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace pbrcheck::fuzz
