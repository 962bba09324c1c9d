// A process-wide memo of a pure function's results: each key computed once (by the first caller;
// another caller of the same key waits for it), then shared. For inputs a run asks for again and
// again that never change while it runs: the built-in environments (ibl/environments.h) and the
// procedural maps (scene/textures.h), which each Renderer of a frame mutant would otherwise
// generate afresh. Entries live as long as the process; a memo is for small, finite key sets.
#pragma once

#include <map>
#include <memory>
#include <mutex>

namespace pbrcheck::util {

template <class Key, class Value>
class Memo {
 public:
  // The value of `compute()` for `key`, computed at most once. An exception from `compute`
  // reaches the caller and nothing is kept, so a later call tries again.
  template <class Compute>
  std::shared_ptr<const Value> get(const Key& key, Compute&& compute) {
    std::shared_ptr<Entry> entry;
    {
      const std::lock_guard lock(mutex_);
      auto& slot = entries_[key];
      if (!slot) slot = std::make_shared<Entry>();
      entry = slot;
    }
    const std::lock_guard lock(entry->mutex);
    if (!entry->value) entry->value = std::make_shared<const Value>(compute());
    return entry->value;
  }

 private:
  struct Entry {
    std::mutex mutex;
    std::shared_ptr<const Value> value;
  };
  std::mutex mutex_;
  std::map<Key, std::shared_ptr<Entry>> entries_;
};

}  // namespace pbrcheck::util
