// The terminal progress bar (cli/progress.h): silent off a terminal and with --quiet,
// PBRCHECK_PROGRESS to force it, the line it draws, its estimate of the time left on a synthetic
// clock, its redraw throttle, and no partial bar left behind by finish().
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "cli/progress.h"

namespace pbrcheck {
namespace {

using cli::Progress;

// What a terminal shows on the last row after `out`: '\r' returns to its start, and each
// character overwrites the one under the cursor.
std::string screen(const std::string& out) {
  std::string row;
  size_t col = 0;
  for (const char c : out) {
    if (c == '\r') {
      col = 0;
    } else if (c == '\n') {
      row.clear();
      col = 0;
    } else {
      if (col < row.size())
        row[col] = c;
      else
        row.push_back(c);
      ++col;
    }
  }
  return row;
}

// Output to a temporary file (not a terminal), with PBRCHECK_PROGRESS unset, and a clock the test
// sets.
class ProgressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("PBRCHECK_PROGRESS")) saved_ = v;
    ::unsetenv("PBRCHECK_PROGRESS");
    file_ = std::tmpfile();
    ASSERT_NE(file_, nullptr);
  }
  void TearDown() override {
    std::fclose(file_);
    if (saved_)
      ::setenv("PBRCHECK_PROGRESS", saved_->c_str(), 1);
    else
      ::unsetenv("PBRCHECK_PROGRESS");
  }
  Progress::Options options(bool quiet = false) {
    return {.quiet = quiet, .out = file_, .now = [this] { return now_; }};
  }
  std::string written() {
    std::fflush(file_);
    std::rewind(file_);
    std::string s;
    char buf[4096];
    while (const size_t n = std::fread(buf, 1, sizeof buf, file_)) s.append(buf, n);
    std::fseek(file_, 0, SEEK_END);
    return s;
  }

  std::FILE* file_ = nullptr;
  double now_ = 100.0;
  std::optional<std::string> saved_;
};

TEST_F(ProgressTest, SilentWhenNotATerminalAndNotForced) {
  {
    Progress bar("sweep", 1000, options());
    EXPECT_FALSE(bar.enabled());
    for (int i = 0; i <= 1000; i += 100) {
      now_ += 1.0;
      bar.update(i);
    }
    bar.finish();
  }
  EXPECT_EQ(written(), "");
}

TEST_F(ProgressTest, EnvironmentForcesItOnOrOffAndQuietWins) {
  ::setenv("PBRCHECK_PROGRESS", "1", 1);
  EXPECT_TRUE(Progress::shouldDraw(file_, false));
  EXPECT_FALSE(Progress::shouldDraw(file_, true));
  {
    Progress bar("sweep", 10, options(/*quiet=*/true));
    bar.update(5);
  }
  EXPECT_EQ(written(), "");
  ::setenv("PBRCHECK_PROGRESS", "0", 1);
  EXPECT_FALSE(Progress::shouldDraw(file_, false));
  ::setenv("PBRCHECK_PROGRESS", "", 1);  // empty: as unset, a file is no terminal
  EXPECT_FALSE(Progress::shouldDraw(file_, false));
}

TEST_F(ProgressTest, ForcedLineHasPercentCountAndTimeLeft) {
  ::setenv("PBRCHECK_PROGRESS", "1", 1);
  Progress bar("BRDF sweep", 1000, options());
  ASSERT_TRUE(bar.enabled());
  now_ += 10.0;
  bar.update(250);
  const std::string out = written();
  EXPECT_EQ(out, "\rBRDF sweep [#####---------------]  25% 250/1000, 10 s elapsed, 30 s left");
  EXPECT_NE(out.find("25%"), std::string::npos);
  EXPECT_NE(out.find("250/1000"), std::string::npos);
  EXPECT_NE(out.find("left"), std::string::npos);
}

TEST_F(ProgressTest, TimeLeftFollowsTheRate) {
  // elapsed * (total - done) / done
  EXPECT_NE(Progress::format("x", 1, 4, 4.0).find(", 12 s left"), std::string::npos);
  EXPECT_NE(Progress::format("x", 10, 135, 10.0).find(", 2 min 5 s left"), std::string::npos);
  EXPECT_NE(Progress::format("x", 1, 2, 3780.0).find(", 1 h 3 min left"), std::string::npos);
  EXPECT_NE(Progress::format("x", 7, 7, 9.0).find("100% 7/7, 9 s elapsed, 0 s left"),
            std::string::npos);
  // Nothing done yet: no rate, no estimate; none either where it is turned off.
  EXPECT_EQ(Progress::format("x", 0, 7, 1.0).find("left"), std::string::npos);
  EXPECT_EQ(Progress::format("x", 3, 7, 1.0, /*eta=*/false).find("left"), std::string::npos);
  EXPECT_EQ(Progress::formatDuration(59.4), "59 s");
  EXPECT_EQ(Progress::formatDuration(60.0), "1 min 0 s");
  EXPECT_EQ(Progress::formatDuration(-1.0), "0 s");
}

TEST_F(ProgressTest, RedrawsAtMostTenTimesASecondAndAlwaysTheEnd) {
  ::setenv("PBRCHECK_PROGRESS", "1", 1);
  Progress bar("sweep", 1000, options());
  for (int i = 1; i < 1000; ++i) {  // 1000 updates over one second
    now_ += 0.001;
    bar.update(i);
  }
  bar.update(1000);
  const std::string out = written();
  const auto redraws = std::count(out.begin(), out.end(), '\r');
  EXPECT_GE(redraws, 10);
  EXPECT_LE(redraws, 12);
  EXPECT_NE(out.rfind("100% 1000/1000"), std::string::npos);
}

TEST_F(ProgressTest, FinishLeavesNoPartialBar) {
  ::setenv("PBRCHECK_PROGRESS", "1", 1);
  Progress bar("a rather long label", 100, options());
  now_ += 1.0;
  bar.update(40);
  bar.setLabel("short");
  now_ += 1.0;
  bar.update(50);  // a shorter line, padded over the longer one
  EXPECT_EQ(screen(written()), "short [##########----------]  50% 50/100, 2 s elapsed, 2 s left" +
                                   std::string(14, ' '));
  bar.finish();
  now_ += 1.0;
  bar.update(60);  // nothing after finish()
  const std::string out = written();
  EXPECT_EQ(out.back(), '\r');
  EXPECT_EQ(screen(out).find_first_not_of(' '), std::string::npos) << "[" << screen(out) << "]";
  EXPECT_EQ(out.find("60/100"), std::string::npos);
  EXPECT_EQ(out.find('\n'), std::string::npos);
}

TEST_F(ProgressTest, ClearErasesAndTheNextUpdateRedraws) {
  ::setenv("PBRCHECK_PROGRESS", "1", 1);
  Progress bar("bench", 10, options());
  bar.update(1);
  bar.clear();
  bar.update(2);  // at once, within the throttle interval: the line was erased
  const std::string out = written();
  EXPECT_NE(out.find("2/10"), std::string::npos) << out;
}

}  // namespace
}  // namespace pbrcheck
