// SPDX-License-Identifier: Apache-2.0
#pragma once
// LruCache<Key, Value>: the `capacity` most recently used values, by key.
//
// - A key is a value type with `operator==` (and copyable); lookups compare
//   it with every entry's key, most recent first (a linear scan: meant for
//   small caches of expensive values, where a key is one struct whose ==
//   is written once next to it, so no field can be forgotten per caller).
// - find() of a present key makes it the most recent; insert() makes the
//   new entry the most recent (replacing an entry with an equal key) and
//   then evicts from the least recent end down to `capacity` (>= 1).
// - Thread-safe: every member takes the cache's own mutex; values are
//   returned by copy (use a shared_ptr for big ones). Two threads missing
//   the same key both compute it unless the caller serialises them.
// - Doubles in a key: compare them with same_bits (core/algo/same_bits.h).

#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <utility>

namespace celfx {

template <typename Key, typename Value>
class LruCache {
 public:
  explicit LruCache(size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// The value kept for `key` (now the most recent), or none.
  std::optional<Value> find(const Key& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first == key) {
        entries_.splice(entries_.begin(), entries_, it);
        return entries_.front().second;
      }
    return std::nullopt;
  }

  /// Keeps `value` for `key` as the most recent, evicting the least recent.
  void insert(Key key, Value value) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first == key) {
        entries_.erase(it);
        break;
      }
    entries_.emplace_front(std::move(key), std::move(value));
    while (entries_.size() > capacity_) entries_.pop_back();
  }

  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
  }

 private:
  size_t capacity_;
  mutable std::mutex mutex_;
  std::list<std::pair<Key, Value>> entries_;  ///< most recent first
};

}  // namespace celfx
