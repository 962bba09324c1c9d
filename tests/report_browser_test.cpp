// The report in a real browser: headless Chromium (Debian's chromium, which setup.sh installs)
// opens index.html from the file system, with no server and no network. Every image loads (the
// page's own check, read back from the DOM), the console stays silent (any console message fails:
// the report logs nothing when all is well), and a screenshot shows the page: the dark header
// band, the green of passing verdicts, and enough different colours to be more than a blank page.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include "io/image_io.h"
#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using test::slurp;

struct Browser {
  int exit_code = -1;
  std::string out, err;
};

// Chromium as CI runs it: headless, no sandbox (root), no GPU, nothing that reaches the network,
// a profile of its own, and a time limit.
Browser chromium(const fs::path& profile, const std::string& args, const fs::path& page) {
  const fs::path out = profile / "stdout", err = profile / "stderr";
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--disable-default-apps --disable-extensions --metrics-recording-only --mute-audio "
      "--user-data-dir='" +
      (profile / "profile").string() + "' --enable-logging=stderr --v=0 " + args + " 'file://" +
      page.string() + "' >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// The page's own load check read back from the DOM (the images it counted, none broken), and no
// console message ("INFO:CONSOLE(line)] "text", source: ..." lines); returns the images counted.
int expectImagesLoadedAndNothingLogged(const Browser& dom) {
  std::smatch m;
  if (!std::regex_search(dom.out, m, std::regex("data-images=\"([0-9]+)\""))) {
    ADD_FAILURE() << "the page's load check did not run";
    return 0;
  }
  const int images = std::stoi(m[1]);
  EXPECT_TRUE(std::regex_search(dom.out, m, std::regex("data-broken=\"([0-9]+)\"")));
  EXPECT_EQ(m[1], "0") << "images that did not load";
  const std::regex console("CONSOLE[^\\n]*");
  for (auto it = std::sregex_iterator(dom.err.begin(), dom.err.end(), console);
       it != std::sregex_iterator(); ++it)
    ADD_FAILURE() << "console message: " << it->str();
  return images;
}

class ReportBrowser : public test::TempDirTest {};

TEST_F(ReportBrowser, EveryImageLoadsNothingIsLoggedAndTheScreenshotShowsThePage) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0)
      << "chromium is not installed: ./setup.sh installs it (apt-get install chromium)";
  ASSERT_EQ(runPbrcheck("validate --quiet --out " + path("run")).exit_code, 0);
  ASSERT_EQ(runPbrcheck("bench --filter 'Frame/(none|all)/r0.50/640x360' --repetitions 4 "
                        "--min-time 0.02 --no-lab --bake-size 32 --out " +
                        path("run/bench.json"))
                .exit_code,
            0);
  const auto r = runPbrcheck("report " + path("run") + " -o " + path("report"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const fs::path page = dir_ / "report" / "index.html";

  // The DOM after the load event: the page counted its images and the broken ones.
  const Browser dom = chromium(dir_, "--virtual-time-budget=10000 --dump-dom", page);
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_GE(expectImagesLoadedAndNothingLogged(dom), 20);

  const fs::path shot = dir_ / "screenshot.png";
  const Browser s = chromium(
      dir_, "--hide-scrollbars --window-size=1280,2400 --screenshot='" + shot.string() + "'", page);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const Image im = readImage(shot, {.channels = 3});
  ASSERT_EQ(im.width, 1280);
  ASSERT_EQ(im.height, 2400);
  auto near = [&](int x, int y, int red, int green_, int blue) {
    return std::abs(im.at(x, y, 0) * 255 - red) < 12 &&
           std::abs(im.at(x, y, 1) * 255 - green_) < 12 &&
           std::abs(im.at(x, y, 2) * 255 - blue) < 12;
  };
  EXPECT_TRUE(near(4, 4, 0x1d, 0x23, 0x30)) << "the header band (#1d2330) at the top";
  int green = 0, white = 0;
  std::set<int> colours;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      green += near(x, y, 0x16, 0x74, 0x3a) ? 1 : 0;  // the pass verdicts
      white += near(x, y, 0xff, 0xff, 0xff) ? 1 : 0;
      colours.insert((static_cast<int>(im.at(x, y, 0) * 31) << 10) |
                     (static_cast<int>(im.at(x, y, 1) * 31) << 5) |
                     static_cast<int>(im.at(x, y, 2) * 31));
    }
  EXPECT_GT(green, 200) << "pass verdicts in green";
  EXPECT_GT(white, im.width * im.height / 10) << "the sections' white panels";
  EXPECT_LT(white, im.width * im.height * 9 / 10) << "more than a blank page";
  EXPECT_GT(colours.size(), 300u) << "text, tables, images and plots";
}

// The fleet page (three result sets) in the same browser: its frames, error maps and difference
// maps all load, and nothing is logged.
TEST_F(ReportBrowser, TheFleetPageLoadsEveryImageAndLogsNothing) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0)
      << "chromium is not installed: ./setup.sh installs it (apt-get install chromium)";
  ASSERT_EQ(runPbrcheck("validate --no-ibl --count 5000 --quiet --out " + path("run")).exit_code,
            0);
  const auto r = runPbrcheck("report " + path("run") + " " + path("run") + " " + path("run") +
                             " -o " + path("fleet"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Browser dom =
      chromium(dir_, "--virtual-time-budget=10000 --dump-dom", dir_ / "fleet" / "index.html");
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_GE(expectImagesLoadedAndNothingLogged(dom), 8)
      << "3 frames, 3 error maps, 2 difference maps";
  EXPECT_NE(dom.out.find("Fleet: 3 GPUs and drivers"), std::string::npos);
}

}  // namespace
}  // namespace pbrcheck
