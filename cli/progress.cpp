// Terminal progress for the long runs (cli/progress.h).
#include "cli/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ostream>

namespace pbrcheck::cli {

bool Progress::shouldDraw(std::FILE* out, bool quiet) {
  if (quiet || out == nullptr) return false;
  if (const char* force = std::getenv("PBRCHECK_PROGRESS"); force && *force) {
    if (std::strcmp(force, "1") == 0) return true;
    if (std::strcmp(force, "0") == 0) return false;
  }
  const int fd = ::fileno(out);
  return fd >= 0 && ::isatty(fd);
}

std::string Progress::formatDuration(double seconds) {
  const auto s = static_cast<int64_t>(std::llround(std::max(0.0, seconds)));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

std::string Progress::format(const std::string& label, int64_t done, int64_t total, double elapsed,
                             bool eta) {
  constexpr int kWidth = 20;
  const double fraction =
      total > 0 ? std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0)
                : 0.0;
  const int filled = static_cast<int>(fraction * kWidth);
  char percent[8];
  std::snprintf(percent, sizeof percent, "%3d%%", static_cast<int>(fraction * 100.0));
  std::string line = label + " [" + std::string(static_cast<size_t>(filled), '#') +
                     std::string(static_cast<size_t>(kWidth - filled), '-') + "] " + percent + " " +
                     std::to_string(done) + "/" + std::to_string(total) + ", " +
                     formatDuration(elapsed) + " elapsed";
  if (eta && done > 0 && total > 0)
    line += ", " +
            formatDuration(elapsed * static_cast<double>(std::max<int64_t>(0, total - done)) /
                           static_cast<double>(done)) +
            " left";
  return line;
}

Progress::Progress(std::string label, int64_t total, Options options)
    : label_(std::move(label)),
      total_(total),
      options_(std::move(options)),
      enabled_(shouldDraw(options_.out, options_.quiet)) {
  start_ = now();
}

double Progress::now() const {
  if (options_.now) return options_.now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void Progress::update(int64_t done) {
  done_ = std::clamp<int64_t>(done, 0, std::max<int64_t>(total_, 0));
  if (!enabled_ || finished_) return;
  const double t = now();
  if (drawn_once_ && done_ < total_ && t - last_draw_ < options_.min_interval) return;
  last_draw_ = t;
  drawn_once_ = true;
  draw(format(label_, done_, total_, t - start_, options_.eta));
}

void Progress::draw(const std::string& text) {
  std::string line = text;
  // A line longer than the terminal would wrap, and '\r' returns to the last row only.
  winsize ws{};
  if (::ioctl(::fileno(options_.out), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1)
    line.resize(std::min(line.size(), static_cast<size_t>(ws.ws_col - 1)));
  const size_t width = line.size();
  if (width < drawn_width_) line.append(drawn_width_ - width, ' ');
  std::fprintf(options_.out, "\r%s", line.c_str());
  std::fflush(options_.out);
  drawn_width_ = width;
}

void Progress::clear() {
  if (!enabled_ || drawn_width_ == 0) return;
  std::fprintf(options_.out, "\r%s\r", std::string(drawn_width_, ' ').c_str());
  std::fflush(options_.out);
  drawn_width_ = 0;
  drawn_once_ = false;  // the next update draws at once
}

void Progress::finish() {
  clear();
  finished_ = true;
}

void Progress::start(const std::string& label, int64_t total, bool eta) {
  clear();
  if (options_.log && !options_.quiet) *options_.log << "... " << label << "\n" << std::flush;
  label_ = label;
  total_ = total;
  options_.eta = eta;
  done_ = 0;
  start_ = now();
  drawn_once_ = false;
  finished_ = false;
  update(0);
}

void Progress::relabel(const std::string& label) {
  label_ = label;
  if (enabled_ && !finished_) {
    drawn_once_ = false;  // redraw at once with the new label
    update(done_);
  }
}

}  // namespace pbrcheck::cli
