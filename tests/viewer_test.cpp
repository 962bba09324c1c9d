// `pbrcheck view` without a display of its own: the test starts Xvfb (Debian's xvfb) on a free
// display number, runs the viewer for a number of frames or a commands file, and looks at its
// screenshots: the panel and the scene, a scripted change (a --set and a click through Dear
// ImGui's input) changing the frame where the sphere is and nowhere else, a saved scene that
// `pbrcheck render` reproduces, the pixel check and a mutant, material changes in place and a
// map toggle rebuilding the renderer; and the message without a display.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "io/image_io.h"
#include "support/assets.h"
#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

// The viewer's layout (viewer/viewer.cpp): a 380-pixel panel on the left, the frame beside it,
// the window at least 720 high. Small frames and bakes keep llvmpipe quick.
constexpr int kPanel = 380, kMinHeight = 720, kW = 640, kH = 360;
const std::string kSmall = " --width 640 --height 360 --bake-size 32";

class Xvfb {
 public:
  // Xvfb :N on the first of 90..99 without a lock file or socket that comes up within 10 s.
  Xvfb() {
    for (int n = 90; n < 100 && display_.empty(); ++n) {
      const std::string number = std::to_string(n);
      std::string lock = "/tmp/.X", socket = "/tmp/.X11-unix/X", display = ":";
      lock += number;
      lock += "-lock";
      socket += number;
      display += number;
      if (fs::exists(lock) || fs::exists(socket)) continue;
      pid_ = fork();
      if (pid_ == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        dup2(null, 1);
        dup2(null, 2);
        execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
               static_cast<char*>(nullptr));
        _exit(127);
      }
      for (int i = 0; i < 100; ++i) {
        int status = 0;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {  // it exited: taken, or no Xvfb
          pid_ = -1;
          if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return;
          break;
        }
        if (fs::exists(socket)) {
          display_ = display;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (display_.empty() && pid_ > 0) stop();
    }
  }
  ~Xvfb() { stop(); }
  const std::string& display() const { return display_; }

 private:
  void stop() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }
  pid_t pid_ = -1;
  std::string display_;
};

class ViewerTest : public test::TempDirTest {
 protected:
  static void SetUpTestSuite() { xvfb_ = std::make_unique<Xvfb>(); }
  static void TearDownTestSuite() { xvfb_.reset(); }
  void SetUp() override {
    test::TempDirTest::SetUp();
    ASSERT_FALSE(xvfb_->display().empty())
        << "Xvfb could not be started on any of :90 .. :99 (apt-get install xvfb; setup.sh does)";
  }
  test::CommandResult view(const std::string& args) const {
    return runPbrcheck("view " + args, "cd " + dir_.string() + " && DISPLAY=" + xvfb_->display());
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  Image read(const std::string& name) const { return readImage(dir_ / name, {.channels = 3}); }

  static inline std::unique_ptr<Xvfb> xvfb_;
};

// Mean of |a - b| (in 1/255) over a rectangle, all channels.
double meanDiff(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(a.at(x, y, c) - b.at(x, y, c));
  return sum * 255.0 / (3.0 * (x1 - x0) * (y1 - y0));
}

double mean(const Image& a, int x0, int y0, int x1, int y1, int c) {
  double sum = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += a.at(x, y, c);
  return sum * 255.0 / ((x1 - x0) * (y1 - y0));
}

// The window holds the panel (Dear ImGui's dark style: the focused title bar's blue, the dark
// window background) and the scene (the sphere differs from the sky around it).
TEST_F(ViewerTest, DefaultSceneScreenshotHasThePanelAndTheScene) {
  const auto r = view("--frames 5 --screenshot shot.png" + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Image shot = read("shot.png");
  ASSERT_EQ(shot.width, kPanel + kW);
  ASSERT_EQ(shot.height, kMinHeight);
  // Title bar: ImGuiCol_TitleBgActive (0.16, 0.29, 0.48) = (41, 74, 122).
  EXPECT_NEAR(mean(shot, 200, 4, 360, 14, 0), 41, 4);
  EXPECT_NEAR(mean(shot, 200, 4, 360, 14, 1), 74, 4);
  EXPECT_NEAR(mean(shot, 200, 4, 360, 14, 2), 122, 4);
  // Window background (0.06, 0.06, 0.06, 0.94) below the last section.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean(shot, 10, 650, 370, 710, c), 14, 4);
  // The sphere at the frame's centre is not the sky at its top corner, and not black.
  const int cx = kPanel + kW / 2, cy = kH / 2;
  const double sphere = mean(shot, cx - 40, cy - 40, cx + 40, cy + 40, 1);
  const double sky = mean(shot, kPanel + 2, 2, kPanel + 42, 42, 1);
  EXPECT_GT(sphere, 40.0);
  EXPECT_GT(std::abs(sphere - sky), 20.0) << "sphere " << sphere << ", sky " << sky;
  // Below the frame (the window is taller than it): black.
  EXPECT_LT(mean(shot, kPanel + 10, kH + 10, kPanel + kW - 10, kMinHeight - 10, 1), 1.0);
}

// A --set of the roughness and a click on the sphere's albedo checkbox (through Dear ImGui's input)
// change the frame where the sphere is, and not the sky; the scene model has both changes.
TEST_F(ViewerTest, ScriptedChangesChangeTheSphereOnly) {
  write("commands.txt",
        "frame 2\n"
        "screenshot a.png\n"
        "set entities.sphere.material.roughness=0.9\n"
        "click entities.sphere.material.maps.albedo\n"
        "screenshot b.png\n"
        "save saved.json\n");
  const auto r = view("--commands commands.txt" + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Image a = read("a.png"), b = read("b.png");
  const int cx = kPanel + kW / 2, cy = kH / 2;
  const double sphere = meanDiff(a, b, cx - 60, cy - 60, cx + 60, cy + 60);
  EXPECT_GT(sphere, 5.0);
  // The sky above the sphere and at the frame's sides, and the frame's bottom rows (the ground),
  // are the same pixels.
  EXPECT_EQ(meanDiff(a, b, kPanel, 0, kPanel + kW, 20), 0.0);
  EXPECT_EQ(meanDiff(a, b, kPanel, 0, kPanel + 100, kH), 0.0);
  EXPECT_EQ(meanDiff(a, b, kPanel + kW - 100, 0, kPanel + kW, kH), 0.0);
  EXPECT_EQ(meanDiff(a, b, kPanel, kH - 10, kPanel + kW, kH), 0.0);
  const auto doc = nlohmann::json::parse(test::slurp(dir_ / "saved.json"));
  for (const auto& e : doc["entities"])
    if (e["name"] == "sphere") {
      EXPECT_FLOAT_EQ(e["material"]["roughness"].get<float>(), 0.9f);
      EXPECT_FALSE(e["material"]["maps"]["albedo"]["enabled"].get<bool>()) << "the click";
      EXPECT_TRUE(e["material"]["maps"]["normal"]["enabled"].get<bool>());
    }
}

// A drag in the frame (through Dear ImGui's input) orbits the camera around its target: the
// distance stays, the target stays, the camera moves sideways.
TEST_F(ViewerTest, DragOrbitsTheCamera) {
  write("commands.txt", "save before.json\ndrag 80 0\nsave after.json\n");
  const auto r = view("--commands commands.txt" + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto camera = [&](const std::string& file) {
    return nlohmann::json::parse(test::slurp(dir_ / file))["camera"];
  };
  const auto before = camera("before.json"), after = camera("after.json");
  const auto p0 = before["position"].get<std::vector<double>>();
  const auto p1 = after["position"].get<std::vector<double>>();
  const auto t = before["target"].get<std::vector<double>>();
  EXPECT_EQ(after["target"], before["target"]);
  const auto distance = [&](const std::vector<double>& p) {
    return std::hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
  };
  EXPECT_NEAR(distance(p1), distance(p0), 1e-4);
  EXPECT_NEAR(p1[1], p0[1], 1e-4);  // a horizontal drag turns about the vertical
  EXPECT_GT(std::hypot(p1[0] - p0[0], p1[2] - p0[2]), 0.1) << "the camera moved";
}

// The scene the viewer saves is the frame it shows: `pbrcheck render` of it at the same size
// gives the viewer's own display frame (both llvmpipe: exact, at most 1/255 allowed).
TEST_F(ViewerTest, SavedSceneRendersTheViewersFrame) {
  write("commands.txt",
        "set entities.sphere.material.roughness=0.3\n"
        "set light.color=[1, 0.5, 0.2]\n"
        "set camera.position=[1, 0.5, 3]\n"
        "set post.tone_mapping=reinhard\n"
        "click entities.sphere.material.maps.emissive\n"
        "frame-png viewer.png\n"
        "save saved.json\n");
  const auto r = view("--commands commands.txt" + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto rendered = runPbrcheck("render " + path("saved.json") + " -o " + path("out") +
                                    " --bake-size 32 --quiet");
  ASSERT_EQ(rendered.exit_code, 0) << rendered.out << rendered.err;
  const Image v = read("viewer.png"), h = read("out/frame.png");
  ASSERT_EQ(v.width, h.width);
  ASSERT_EQ(v.height, h.height);
  ASSERT_EQ(v.width, kW);
  float worst = 0;
  int64_t differ = 0;
  for (size_t i = 0; i < v.pixels.size(); ++i) {
    const float d = std::abs(v.pixels[i] - h.pixels[i]);
    worst = std::max(worst, d);
    differ += d > 0;
  }
  EXPECT_LE(worst * 255.0f, 1.0f + 1e-3f) << differ << " values differ";
  RecordProperty("values_differing", static_cast<int>(differ));
}

// Validate on the shipped shaders passes; with a frame mutant switched on in the Validate panel
// it fails, and the heat map shows over the frame.
TEST_F(ViewerTest, ValidatePassesAndCatchesAMutant) {
  write("commands.txt",
        "click panel.Entities\n"  // collapsed, so that the mutants' list is in the window
        "click panel.Validate\n"
        "validate\n"
        "screenshot pass.png\n"
        "click mutant.ao-on-direct-light\n"  // the panel's radio button
        "validate\n"
        "screenshot fail.png\n");
  const auto r = view("--commands commands.txt --width 320 --height 180 --bake-size 32");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto first = r.out.find("validate: pass");
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("validate: FAIL", first), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shadePointLight "), std::string::npos) << r.out;
  // The failing pixels are yellow in the heat map (inferno at the top: R and G high, B low).
  const Image fail = read("fail.png");
  const int cx = kPanel + 160, cy = 90;
  EXPECT_GT(mean(fail, cx - 20, cy - 20, cx + 20, cy + 20, 0), 150.0);
}

// The counts of the `stats` lines in the viewer's output: {renderers built, changes in place}.
std::vector<std::pair<long, long>> statsLines(const std::string& out) {
  std::vector<std::pair<long, long>> lines;
  const std::string key = "renderer builds: ";
  for (auto at = out.find(key); at != std::string::npos; at = out.find(key, at + 1)) {
    long builds = -1, updates = -1;
    std::sscanf(out.c_str() + at, "renderer builds: %ld (last %*f ms), in place: %ld", &builds,
                &updates);
    lines.emplace_back(builds, updates);
  }
  return lines;
}

// A material slider's change (here its --set) goes to the renderer in place: no new Renderer
// (and no bake), as the `stats` command counts them; the pixel check passes on the frame after
// it; a map toggle builds a new Renderer.
TEST_F(ViewerTest, MaterialChangesGoInPlaceAMapToggleRebuilds) {
  write("commands.txt",
        "frame 2\n"
        "stats\n"
        "set entities.sphere.material.roughness=0.9\n"
        "frame 2\n"
        "stats\n"
        "set entities.sphere.material.opacity=0.5\n"
        "set entities.sphere.material.metalness=0.3\n"
        "set entities.sphere.transform.translation=[0.1, 0, 0]\n"
        "validate\n"
        "stats\n"
        "click entities.sphere.material.maps.albedo\n"
        "frame 1\n"
        "stats\n"
        "save saved.json\n");
  const auto r = view("--commands commands.txt --width 320 --height 180 --bake-size 32");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto stats = statsLines(r.out);
  ASSERT_EQ(stats.size(), 4u) << r.out;
  EXPECT_EQ(stats[0].first, 1) << r.out;
  EXPECT_EQ(stats[1].first, 1) << "the roughness rebuilt the renderer\n" << r.out;
  EXPECT_GT(stats[1].second, stats[0].second) << r.out;
  EXPECT_EQ(stats[2].first, 1) << "opacity, metalness or the transform rebuilt it\n" << r.out;
  EXPECT_GT(stats[2].second, stats[1].second) << r.out;
  EXPECT_EQ(stats[3].first, 2) << "the albedo map's toggle builds a new renderer\n" << r.out;
  EXPECT_NE(r.out.find("validate: pass"), std::string::npos) << r.out;
  const auto doc = nlohmann::json::parse(test::slurp(dir_ / "saved.json"));
  for (const auto& e : doc["entities"])
    if (e["name"] == "sphere") {
      EXPECT_FLOAT_EQ(e["material"]["roughness"].get<float>(), 0.9f);
      EXPECT_FLOAT_EQ(e["material"]["opacity"].get<float>(), 0.5f);
      EXPECT_FALSE(e["material"]["maps"]["albedo"]["enabled"].get<bool>()) << "the click";
    }
}

// Without a display: one line naming `pbrcheck render` as the headless way, exit code 2.
TEST_F(ViewerTest, NoDisplayNamesTheHeadlessWay) {
  const auto r = runPbrcheck("view --frames 1", "env -u DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pbrcheck view: no display (DISPLAY is not set)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("pbrcheck render SCENE -o DIR"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
}

// A bad commands file is an input error naming its line, before any window opens.
TEST_F(ViewerTest, BadCommandsFileNamesTheLine) {
  write("commands.txt", "frame 1\nspin 3\n");
  const auto r = view("--commands commands.txt" + kSmall);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("commands.txt:2: unknown command 'spin'"), std::string::npos) << r.err;
}

// The lab's scene (its HDR, DamagedHelmet, the Lantern, the textured sphere) in the viewer.
TEST_F(ViewerTest, LabScene) {
  PBRCHECK_REQUIRE_ASSET(helmet, "models/DamagedHelmet/glTF/DamagedHelmet.gltf");
  const auto r = view(std::string(PBRCHECK_SOURCE_DIR) + "/scenes/lab.json --frames 3" +
                      " --screenshot lab.png" + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Image shot = read("lab.png");
  ASSERT_EQ(shot.width, kPanel + kW);
  // The sphere at the centre, and the helmet at its left, differ from the park behind them.
  const int cx = kPanel + kW / 2, cy = kH / 2;
  EXPECT_GT(mean(shot, cx - 20, cy - 20, cx + 20, cy + 20, 1) +
                mean(shot, cx - 160, cy - 20, cx - 120, cy + 20, 1),
            20.0);
  EXPECT_NEAR(mean(shot, 200, 4, 360, 14, 2), 122, 4);  // the panel's title bar
}

}  // namespace
}  // namespace pbrcheck
