// --select (store/run_select.h): every term must hold; =, != and ~ (a POSIX ERE found in the
// field) over the run's fields; a bad term is an InputError naming --select and the term.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "store/run_select.h"
#include "tests/support/errors.h"

namespace pbrcheck::store {
namespace {

using test::errorOf;
using ::testing::HasSubstr;

const RunSummary kZink{"job42.3",
                       "pbrcheck validate",
                       "2026-12-18T07:00:00Z",
                       "1a2b3c4",
                       "node1",
                       "zink Vulkan 1.3(llvmpipe (LLVM 15.0.6, 256 bits) (MESA_LLVMPIPE))",
                       "zink on swrast",
                       "3/8",
                       true};

TEST(RunSelect, TheEmptySelectionTakesEveryRun) { EXPECT_TRUE(RunSelect("")(kZink)); }

TEST(RunSelect, EveryTermMustHold) {
  EXPECT_TRUE(RunSelect("gpu~zink")(kZink));
  EXPECT_TRUE(RunSelect("gpu~zink,commit=1a2b3c4,pass=1")(kZink));
  EXPECT_FALSE(RunSelect("gpu~zink,commit=ffff")(kZink));
  EXPECT_TRUE(RunSelect("run_id~^job42\\.")(kZink));
  EXPECT_FALSE(RunSelect("run_id~^job4\\.")(kZink));
  EXPECT_TRUE(RunSelect("tool!=pbrcheck bake")(kZink));
  EXPECT_FALSE(RunSelect("tool!=pbrcheck validate")(kZink));
  EXPECT_TRUE(RunSelect("shard=3/8,machine=node1")(kZink));
  EXPECT_FALSE(RunSelect("pass=0")(kZink));
}

TEST(RunSelect, ABadTermIsAnInputErrorNamingIt) {
  EXPECT_THAT(errorOf([] { RunSelect("colour=red"); }),
              HasSubstr("--select colour=red: term 'colour=red': unknown field colour"));
  EXPECT_THAT(errorOf([] { RunSelect("gpu~("); }), HasSubstr("not a regular expression"));
  EXPECT_THAT(errorOf([] { RunSelect("gpu"); }), HasSubstr("expected FIELD=VALUE"));
  EXPECT_THAT(errorOf([] { RunSelect("gpu=a,,tool=b"); }), HasSubstr("term ''"));
  EXPECT_THAT(errorOf([] { RunSelect("gpu!zink"); }), HasSubstr("expected != after gpu"));
}

}  // namespace
}  // namespace pbrcheck::store
