// The BRDF equivalence check: the GLSL BRDF under test (brdf/brdf.glsl, a user's file, or a
// mutant) evaluated on the GPU over a sweep, and every term compared with the double reference on
// identical float inputs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "check/brdf_sample.h"
#include "check/sweep.h"
#include "check/term_stats.h"
#include "gpu/buffer.h"
#include "gpu/program.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

// The GLSL that stands in for `#include "brdf/brdf.glsl"` in the kernel.
struct BrdfUnderTest {
  std::string display_name;  // e.g. "brdf/brdf.glsl", "my_brdf.glsl", "brdf/brdf.glsl [mutant x]"
  std::string text;
  std::filesystem::path directory;  // for its own #includes
};

BrdfUnderTest shippedBrdf();
// A user's file; InputError where it cannot be read or lacks an entry point (named).
BrdfUnderTest userBrdf(const std::filesystem::path& file);

// The entry points a BRDF file must define, as GLSL prototypes.
const std::vector<std::string>& brdfEntryPoints();
// Names the entry points `source` (includes resolved) does not define.
std::vector<std::string> missingEntryPoints(const std::string& source);

// The compute kernel with `brdf` in place, and the buffers it runs on, kept from one batch to the
// next (allocating them afresh costs more than the dispatch).
class BrdfKernel {
 public:
  // ShaderError (exit 2) if the kernel does not compile with `brdf`.
  explicit BrdfKernel(const BrdfUnderTest& brdf);
  // Every term of every sample; the result stays valid until the next call.
  const std::vector<BrdfGpuResult>& run(const std::vector<BrdfSample>& samples);
  const gpu::Program& program() const { return program_; }

 private:
  std::string name_;  // the BRDF under test, as the watchdog names it
  gpu::Program program_;
  gpu::StorageBuffer in_, out_;
  size_t capacity_ = 0;
  std::vector<BrdfGpuResult> results_;
};

struct BrdfComparison {
  std::vector<TermStats> terms;
  bool pass() const;
  const TermStats* find(const std::string& term) const;
};

// Accumulates the comparison over batches of a sweep. The reference evaluation is
// multi-threaded; statistics merge in sample order, so they do not depend on the thread count.
class BrdfComparer {
 public:
  explicit BrdfComparer(const ref::BrdfModel& model);
  ~BrdfComparer();
  void add(int64_t first_index, const std::vector<BrdfSample>& samples,
           const std::vector<BrdfGpuResult>& gpu);
  BrdfComparison finish() const;

 private:
  ref::BrdfModel model_;
  std::vector<TermAccumulator> total_;
};

// The whole check: the sweep in batches of `batch` samples through the kernel and the reference.
// `progress(done, total)` is called after each batch when given.
BrdfComparison checkBrdf(BrdfKernel& kernel, const SweepSpec& sweep, const ref::BrdfModel& model,
                         int64_t batch = 1 << 18,
                         const std::function<void(int64_t, int64_t)>& progress = {});

// The inputs of one configuration, printed in full ("N = (x, y, z) ..."), for the worst cases.
std::string describeSample(const BrdfSample& s);

}  // namespace pbrcheck::check
