// `--driver llvmpipe|zink` (gpu/driver.h): the run is on the driver asked for, and its results say
// so; a driver that is not there, or a name that is none, is an input error.
#include <gtest/gtest.h>

#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

using test::runPbrcheck;

class DriverCli : public test::TempDirTest {
 protected:
  // A short validate on `driver`; its result document.
  test::CommandResult validateOn(const std::string& driver) {
    return runPbrcheck("validate --count 2000 --no-ibl --quiet --json " + path(driver + ".json") +
                       " --driver " + driver);
  }
};

TEST_F(DriverCli, EachDriverRunsAndIsNamedInTheProvenance) {
  for (const std::string driver : {"llvmpipe", "zink"}) {
    const auto r = validateOn(driver);
    if (driver == "zink" && r.exit_code == 2 &&
        r.err.find("mesa-vulkan-drivers") != std::string::npos)
      GTEST_SKIP() << "no Vulkan driver for zink on this machine: " << r.err;
    ASSERT_EQ(r.exit_code, 0) << driver << ": " << r.err;
    const auto doc = test::readResult(path(driver + ".json"));
    EXPECT_EQ(doc.provenance.gpu.renderer.rfind(driver, 0), 0u) << doc.provenance.gpu.renderer;
    EXPECT_EQ(doc.provenance.gpu.driver.rfind(driver + " on ", 0), 0u) << doc.provenance.gpu.driver;
  }
}

TEST_F(DriverCli, ANameThatIsNoDriverIsRefused) {
  const auto option = runPbrcheck("validate --driver radv --no-ibl --count 10 --quiet");
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_NE(option.err.find("--driver radv: not a driver (default, llvmpipe or zink)"),
            std::string::npos)
      << option.err;
  const auto env = runPbrcheck("validate --no-ibl --count 10 --quiet", "PBRCHECK_DRIVER=radv");
  EXPECT_EQ(env.exit_code, 2);
  EXPECT_NE(env.err.find("PBRCHECK_DRIVER radv: not a driver"), std::string::npos) << env.err;
}

}  // namespace
}  // namespace pbrcheck
