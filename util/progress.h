// What a long task tells while it runs (validate's stages, bake, bench): phases of known size,
// advanced as their work is done. The CLI draws it on the terminal (cli/progress.h); a caller
// that wants nothing passes silentProgress(). Stages report through this one interface only.
#pragma once

#include <cstdint>
#include <string>

namespace pbrcheck::util {

class Progress {
 public:
  virtual ~Progress() = default;
  // A new phase: `label`, `total` units of work (0 when unknown); `eta` when done / total
  // measures the time (an estimate of the time left is shown then).
  virtual void start(const std::string& label, int64_t total, bool eta = true) = 0;
  virtual void advance(int64_t units = 1) = 0;
  // What runs now within the phase (a bake's stage), shown in place of the label.
  virtual void relabel(const std::string& label) = 0;
  // The phase is over.
  virtual void finish() = 0;
};

// Tells nobody.
Progress& silentProgress();

}  // namespace pbrcheck::util
