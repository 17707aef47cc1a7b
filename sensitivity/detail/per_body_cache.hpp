#pragma once
// Derivatives condensed once per superelement body and kept while the body lives: a batch's
// poses share the bodies of the process's superelement store. The first caller to reach a body
// computes its value; callers that reach the same body meanwhile wait for that result, callers
// at other bodies compute theirs at the same time (the work runs outside the lock). An entry is
// reused only with an equal key (what the value depends on besides the body).
#include <cstdint>
#include <exception>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "fem/superelement.hpp"

namespace pkm::sensitivity::detail {

template <class Key, class Value>
class PerBodyCache {
 public:
  /// The value for (body, key), from make() (returning Value) on the first call; a failure
  /// rethrows to every caller that waited for it, and a later call tries again.
  template <class Make>
  std::shared_ptr<const Value> get(const std::shared_ptr<const fem::Superelement>& body, const Key& key, Make&& make) {
    std::promise<std::shared_ptr<const Value>> promise;
    std::shared_future<std::shared_ptr<const Value>> known;
    std::uint64_t mine = 0;
    {
      const std::lock_guard lock(mutex_);
      const auto it = entries_.find(body.get());
      if (it != entries_.end() && it->second.body.lock() == body && it->second.key == key) {
        known = it->second.value;
      } else {
        std::erase_if(entries_, [](const auto& entry) { return entry.second.body.expired(); });
        mine = ++generation_;
        entries_[body.get()] = Entry{body, key, promise.get_future().share(), mine};
      }
    }
    if (known.valid()) return known.get();
    try {
      auto value = std::make_shared<const Value>(std::forward<Make>(make)());
      promise.set_value(value);
      return value;
    } catch (...) {
      promise.set_exception(std::current_exception());
      const std::lock_guard lock(mutex_);
      const auto it = entries_.find(body.get());
      if (it != entries_.end() && it->second.generation == mine) entries_.erase(it);  // not a later call's entry
      throw;
    }
  }

 private:
  struct Entry {
    std::weak_ptr<const fem::Superelement> body;
    Key key;
    std::shared_future<std::shared_ptr<const Value>> value;
    std::uint64_t generation;  // the call that made the entry
  };
  std::mutex mutex_;
  std::uint64_t generation_ = 0;
  std::map<const fem::Superelement*, Entry> entries_;
};

}  // namespace pkm::sensitivity::detail
