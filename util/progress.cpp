#include "util/progress.h"

namespace pbrcheck::util {
namespace {

class Silent final : public Progress {
 public:
  void start(const std::string&, int64_t, bool) override {}
  void advance(int64_t) override {}
  void relabel(const std::string&) override {}
  void finish() override {}
};

}  // namespace

Progress& silentProgress() {
  static Silent silent;
  return silent;
}

}  // namespace pbrcheck::util
