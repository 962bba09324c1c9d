// The shared public assets (HDR environments, glTF models, texture sets) beside the project:
// found through $PBRCHECK_ASSETS, default ../shared/assets from the source tree. Tests that need
// them say plainly when they are absent and skip.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace pbrcheck::test {

inline std::filesystem::path assetsDir() {
  if (const char* d = std::getenv("PBRCHECK_ASSETS"); d && *d) return d;
  return std::filesystem::path(PBRCHECK_SOURCE_DIR) / ".." / "shared" / "assets";
}

// The asset's path, or empty when it is not there.
inline std::filesystem::path asset(const std::string& relative) {
  const auto p = assetsDir() / relative;
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) ? p : std::filesystem::path();
}

}  // namespace pbrcheck::test

// Skips the test, saying which asset is missing and where it was looked for.
#define PBRCHECK_REQUIRE_ASSET(var, relative)                                                   \
  const auto var = ::pbrcheck::test::asset(relative);                                           \
  if (var.empty())                                                                              \
  GTEST_SKIP() << "asset " << (relative) << " is absent from " << ::pbrcheck::test::assetsDir() \
               << " (set PBRCHECK_ASSETS to the folder of ../shared/assets)"
