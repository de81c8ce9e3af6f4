// SPDX-License-Identifier: Apache-2.0
#pragma once
// HairInbetween's plans kept in memory: an interval's (core/hair/
// interval_plan.h) or a cloned motion's (reference_locks.h), by PlanKey:
// everything the plan is built from, compared field by field. The
// simulations behind them (IntervalCache) and the simulationCache file
// (build_plan_with_file, whose on-disk key is interval_cache_key's) too.

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/algo/lru_cache.h"
#include "core/hair/interval_plan.h"
#include "core/motion_clone/clone_motion.h"

namespace celfx::motion_clone {

struct PlanKey {
  std::string kind;  ///< the keys' source ("raster", "layers", "svg"); Clone motion: "clone/" and it
  Roi frame{};       ///< locks found by name: the keys' frame
  /// The locks' names and hash_pixels, key A's then key B's (raster keys:
  /// "" and each key's hash).
  std::vector<std::pair<std::string, std::uint64_t>> locks;
  double a = 0, b = 0;    ///< the key frames (Clone motion: the key's, twice)
  hair::HairParams params;  ///< compared by hair::same_plan_params
  std::uint64_t tracks = 0;  ///< Clone motion: its tracks' TrackSet::hash
  CloneParams clone;
  int reference_lock = 0;
  /// Field by field: a new member must be added here.
  bool operator==(const PlanKey& o) const;

  /// The key of raster keys ka (frame a) and kb (frame b): their pixels.
  static PlanKey of_keys(ConstImageView ka, ConstImageView kb, double a, double b, const hair::HairParams& p);
  /// The key of locks found by name (`sets` in order: each lock's name and
  /// pixels), from `kind`'s source over `frame`.
  static PlanKey of_locks(std::string kind, const Roi& frame,
                          std::initializer_list<const std::vector<hair::KeyLock>*> sets, double a, double b,
                          const hair::HairParams& p);
};

class PlanCache {
 public:
  /// The plan for `key`: kept (the 8 most recent), or built by `build`
  /// (taking its simulations from simulations()) with key.params'
  /// simulationCache file for key.a behind it (hair::build_plan_with_file's
  /// `warnings` and `note`), then kept. One plan is built at a time, so that
  /// concurrent renders of an interval build it (and write its file) once.
  Status get(std::shared_ptr<const hair::IntervalPlan>& out, const PlanKey& key,
             const std::function<Status(hair::IntervalPlan&)>& build, std::vector<std::string>& warnings,
             std::string& note);
  hair::IntervalCache& simulations() { return simulations_; }

 private:
  std::mutex build_mutex_;
  LruCache<PlanKey, std::shared_ptr<const hair::IntervalPlan>> plans_{8};
  hair::IntervalCache simulations_;
};

}  // namespace celfx::motion_clone
