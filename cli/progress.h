// Terminal progress for the long runs (validate's stages, bake, bench): util::Progress as one line
// on stderr, redrawn in place with '\r', "label [########------------]  40% 400/1000, 12 s
// elapsed, 18 s left". It draws nothing unless stderr is a terminal, nothing with --quiet;
// PBRCHECK_PROGRESS=1 draws it through a pipe too, PBRCHECK_PROGRESS=0 never. With a log stream
// each phase also writes "... label" there when it starts (validate's stdout, not quiet).
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

#include "util/progress.h"

namespace pbrcheck::cli {

// How a Progress draws.
struct ProgressOptions {
  bool quiet = false;           // --quiet: draw nothing
  bool eta = true;              // the time left, where done / total measures the work
  std::FILE* out = stderr;      // a terminal, or anything with PBRCHECK_PROGRESS=1
  std::function<double()> now;  // seconds of a monotonic clock; std::chrono::steady_clock if empty
  double min_interval = 0.1;    // seconds between redraws (the last one is always drawn)
  std::ostream* log = nullptr;  // where start() writes "... label"
};

class Progress final : public util::Progress {
 public:
  using Options = ProgressOptions;

  explicit Progress(Options options = {}) : Progress("", 0, std::move(options)) {}
  Progress(std::string label, int64_t total, Options options = {});
  ~Progress() override { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }
  int64_t done() const { return done_; }
  void update(int64_t done);
  void setLabel(std::string label) { label_ = std::move(label); }

  // util::Progress: a new phase (the clock restarts), its work, its label.
  void start(const std::string& label, int64_t total, bool eta = true) override;
  void advance(int64_t n = 1) override { update(done_ + n); }
  void relabel(const std::string& label) override;
  void setTotal(int64_t total) { total_ = total; }
  // Erases the line, before other output to the same terminal; the next update draws it again.
  void clear();
  // Erases the line: nothing is drawn until the next phase starts.
  void finish() override;

  // The line as drawn (no '\r'): `done` of `total` after `elapsed` seconds.
  static std::string format(const std::string& label, int64_t done, int64_t total, double elapsed,
                            bool eta = true);
  // "12 s", "2 min 5 s", "1 h 3 min".
  static std::string formatDuration(double seconds);
  // Whether a bar draws on `out`: never when quiet; PBRCHECK_PROGRESS=1 on, =0 off; otherwise
  // where `out` is a terminal.
  static bool shouldDraw(std::FILE* out, bool quiet);

 private:
  double now() const;
  void draw(const std::string& line);

  std::string label_;
  int64_t total_;
  Options options_;
  bool enabled_;
  double start_ = 0.0, last_draw_ = 0.0;
  int64_t done_ = 0;
  size_t drawn_width_ = 0;  // characters of the line now on the terminal (0: none)
  bool drawn_once_ = false, finished_ = false;
};

}  // namespace pbrcheck::cli
