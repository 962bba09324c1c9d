// Determinism: two runs of validate, bake and render give byte-identical JSON, timestamps,
// timings and command lines aside, and byte-identical images; two pbrcheck processes running at
// once, into their own folders, share no temporary file and both succeed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <thread>

#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runPbrcheck;
using test::slurp;

// The keys whose values differ between runs by nature: wall times and when and how it ran.
json withoutRunFacts(json j) {
  if (j.is_object()) {
    for (const char* key : {"timing", "timing_seconds", "timing_ms", "date", "command"})
      j.erase(key);
    for (auto& [k, v] : j.items()) v = withoutRunFacts(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = withoutRunFacts(v);
  }
  return j;
}

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

// Every file of `a` and `b`: the same names; JSON equal without the run facts; the rest
// (EXR, PNG) byte for byte.
void expectSameOutputs(const fs::path& a, const fs::path& b) {
  const auto names = filesIn(a);
  EXPECT_EQ(names, filesIn(b));
  EXPECT_FALSE(names.empty());
  for (const auto& n : names) {
    if (!fs::exists(b / n)) continue;
    if (fs::path(n).extension() == ".json") {
      const json ja = withoutRunFacts(json::parse(slurp(a / n)));
      const json jb = withoutRunFacts(json::parse(slurp(b / n)));
      EXPECT_EQ(ja.dump(1), jb.dump(1)) << n;
    } else {
      EXPECT_TRUE(slurp(a / n) == slurp(b / n)) << n << " differs byte for byte";
    }
  }
}

class Determinism : public test::TempDirTest {};

TEST_F(Determinism, ValidateTwiceGivesTheSameResultAndImages) {
  for (const char* run : {"one", "two"})
    ASSERT_EQ(runPbrcheck("validate --quiet --out " + path(run)).exit_code, 0);
  expectSameOutputs(dir_ / "one", dir_ / "two");
}

TEST_F(Determinism, BakeTwiceGivesTheSameFiles) {
  for (const char* run : {"one", "two"})
    ASSERT_EQ(runPbrcheck("bake builtin:studio --size 64 --irradiance-source-size 32 --samples 256 "
                          "--dfg-size 32 --quiet -o " +
                          path(run))
                  .exit_code,
              0);
  expectSameOutputs(dir_ / "one", dir_ / "two");
}

TEST_F(Determinism, RenderTwiceGivesTheSameFrames) {
  for (const char* run : {"one", "two"})
    ASSERT_EQ(
        runPbrcheck("render --width 160 --height 90 --check --quiet -o " + path(run)).exit_code, 0);
  expectSameOutputs(dir_ / "one", dir_ / "two");
}

// Two processes at once, each into its own folder: both succeed, with the same frames, and
// neither leaves a temporary file in the other's way.
TEST_F(Determinism, TwoProcessesAtOnceShareNoTemporaryFile) {
  test::CommandResult a, b;
  std::thread ta(
      [&] { a = runPbrcheck("render --width 160 --height 90 --quiet -o " + path("a")); });
  std::thread tb(
      [&] { b = runPbrcheck("render --width 160 --height 90 --quiet -o " + path("b")); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  expectSameOutputs(dir_ / "a", dir_ / "b");
  for (const auto& n : filesIn(dir_)) EXPECT_EQ(n.find(".tmp"), std::string::npos) << n;
}

}  // namespace
}  // namespace pbrcheck
