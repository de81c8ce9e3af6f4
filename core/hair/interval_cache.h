// SPDX-License-Identifier: Apache-2.0
#pragma once
// IntervalCache: interval simulations computed once and shared, so that a
// host asking frames in any order, from any thread, gets bitwise the same
// motion (an OFX host renders frames out of order and in parallel; the
// simulation runs from key A, so each frame needs the whole interval).
//
// The key is the exact bytes of every input and parameter (not only a
// hash of them), so two different inputs never share a result.

#include <cstddef>
#include <cstdint>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/hair/interval.h"
#include "core/status.h"

namespace celfx::hair {

/// The bytes identifying simulate_interval(keys, params): every field, in
/// a fixed order, after a version tag.
std::string interval_cache_key(const LockKeys& keys, const IntervalParams& params);

class IntervalCache {
 public:
  /// Keeps the `capacity` most recently used results (>= 1).
  explicit IntervalCache(size_t capacity = 64) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// The result of simulate_interval(keys, params), or with no key B
  /// (keys.key_b empty) of simulate_free_motion(keys.key_a, params): the
  /// free motion from one key. Concurrent callers with
  /// the same inputs wait for one computation; a failure is returned to all
  /// of them and not kept.
  Status get(std::shared_ptr<const IntervalResult>& out, const LockKeys& keys, const IntervalParams& params);

  /// Keeps `result` as the simulation whose interval_cache_key is `key`
  /// (one read from a file: HairInbetween's simulationCache), unless the
  /// cache has that key already. Not counted as a computation.
  void insert(const std::string& key, std::shared_ptr<const IntervalResult> result);

  size_t size() const;
  /// How many simulations this cache has run (for tests and statistics).
  size_t computations() const;

 private:
  using Outcome = std::pair<Status, std::shared_ptr<const IntervalResult>>;
  struct Entry {
    std::shared_future<Outcome> result;
    std::list<std::string>::iterator lru;
    std::uint64_t id = 0;  ///< which computation filled it
  };
  size_t capacity_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Entry> entries_;
  std::list<std::string> lru_;  ///< most recent first
  size_t computations_ = 0;
};

}  // namespace celfx::hair
