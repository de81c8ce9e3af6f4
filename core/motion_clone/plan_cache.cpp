// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/plan_cache.h"

#include "core/algo/same_bits.h"
#include "core/image/hash.h"

namespace celfx::motion_clone {

bool PlanKey::operator==(const PlanKey& o) const {
  return kind == o.kind && frame == o.frame && locks == o.locks && same_bits(a, o.a) && same_bits(b, o.b) &&
         hair::same_plan_params(params, o.params) && tracks == o.tracks && clone == o.clone &&
         reference_lock == o.reference_lock;
}

PlanKey PlanKey::of_keys(ConstImageView ka, ConstImageView kb, double a, double b, const hair::HairParams& p) {
  PlanKey key;
  key.kind = "raster";
  key.locks = {{"", hash_pixels(ka)}, {"", hash_pixels(kb)}};
  key.a = a, key.b = b, key.params = p;
  return key;
}

PlanKey PlanKey::of_locks(std::string kind, const Roi& frame,
                          std::initializer_list<const std::vector<hair::KeyLock>*> sets, double a, double b,
                          const hair::HairParams& p) {
  PlanKey key;
  key.kind = std::move(kind), key.frame = frame, key.a = a, key.b = b, key.params = p;
  for (const auto* locks : sets)
    for (const hair::KeyLock& l : *locks) key.locks.emplace_back(l.name, hash_pixels(l.pixels.cview()));
  return key;
}

Status PlanCache::get(std::shared_ptr<const hair::IntervalPlan>& out, const PlanKey& key,
                      const std::function<Status(hair::IntervalPlan&)>& build, std::vector<std::string>& warnings,
                      std::string& note) {
  std::lock_guard<std::mutex> lock(build_mutex_);
  if (auto kept = plans_.find(key)) {
    out = *kept;
    return Status::ok();
  }
  std::string path;
  if (!key.params.simulation_cache.empty())
    if (Status s = hair::interval_file_path(path, key.params.simulation_cache, key.a); !s) return s;
  auto plan = std::make_shared<hair::IntervalPlan>();
  if (Status s = hair::build_plan_with_file(*plan, path, simulations_, build, warnings, note); !s) return s;
  plans_.insert(key, plan);
  out = std::move(plan);
  return Status::ok();
}

}  // namespace celfx::motion_clone
