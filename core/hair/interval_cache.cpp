// SPDX-License-Identifier: Apache-2.0
#include "core/hair/interval_cache.h"

#include "core/hair/free_motion.h"

#include "core/hair/byte_writer.h"

#include <cstring>
#include <exception>
#include <new>
#include <type_traits>

namespace celfx::hair {

namespace {

// Adding a field to one of these structs must add it to the key below; the
// sizes catch the addition (they are plain structs of 8-byte fields).
static_assert(sizeof(linkage::JointParams) == 9 * 8, "JointParams changed: update interval_cache_key");
static_assert(sizeof(linkage::WindParams) == 8 * 8, "WindParams changed: update interval_cache_key");
static_assert(sizeof(ConvergenceParams) == 10 * 8, "ConvergenceParams changed: update interval_cache_key");

}  // namespace

std::string interval_cache_key(const LockKeys& keys, const IntervalParams& p) {
  ByteWriter w;
  for (char c : std::string("celfx.hair.interval.2")) w.put(c);
  for (const auto* key : {&keys.key_a, &keys.key_b}) {
    w.put(std::uint64_t(key->size()));
    for (const Vec2& v : *key) w.put(v);
  }
  // A forked lock's links (only then, so that serial keys stay what they were).
  if (!keys.parent.empty()) {
    for (char ch : std::string("tree")) w.put(ch);
    w.put(std::uint64_t(keys.parent.size()));
    for (int q : keys.parent) w.put(q);
  }
  w.put(p.frames);
  w.put(p.fps);
  const linkage::SimulationParams& s = p.sim;
  w.put(s.step);
  w.put(s.gravity);
  w.put(s.radius);
  w.put(s.density);
  const linkage::JointParams& j = s.joints;
  for (double v : {j.ks, j.kd, j.part_gain[0], j.part_gain[1], j.part_gain[2], j.limit_low, j.limit_high, j.limit_ks,
                   j.limit_kd})
    w.put(v);
  const linkage::WindParams& wd = s.wind;
  for (double v : {wd.direction, wd.speed, wd.air_density, wd.width, wd.gust_amplitude, wd.gust_period}) w.put(v);
  w.put(wd.gust_seed);
  // Put only when set, so that the keys of files written before it (the
  // in-betweens never set it) stay what they were.
  if (wd.still_air > 0) w.put(wd.still_air);
  const ConvergenceParams& c = p.convergence;
  for (double v : {c.cycles, c.min_frequency, c.gain_exponent, c.damping_ratio, c.arrive_after, c.arrive_angle, c.arrive_rate})
    w.put(v);
  // Late only (so that the keys of Blend, the default, stay what they were).
  if (c.schedule == ConvergenceSchedule::Late) {
    w.put(std::uint64_t(1));
    w.put(c.late_distance);
    w.put(c.late_start);
  }
  w.put(std::uint64_t(p.impulses.size()));
  for (const linkage::Impulse& im : p.impulses) {
    w.put(im.link);
    w.put(im.time);
    w.put(im.impulse);
    w.put(im.position);
  }
  w.put(std::uint64_t(p.head.size()));
  for (const Vec2& v : p.head) w.put(v);
  w.put(std::uint64_t(p.forcing.size()));
  for (const Forcing& f : p.forcing) {
    w.put(f.gravity);
    w.put(f.wind_direction);
    w.put(f.wind_speed);
    w.put(f.gust_amplitude);
  }
  // Put only with a collider (keys without one stay what they were).
  if (p.collider) {
    for (char ch : std::string("collider")) w.put(ch);
    w.put(p.collider_id);
    w.put(std::uint64_t(p.contact_radius.size()));
    for (double r : p.contact_radius) w.put(r);
  }
  return w.take();
}

Status IntervalCache::get(std::shared_ptr<const IntervalResult>& out, const LockKeys& keys,
                          const IntervalParams& params) {
  std::string key = interval_cache_key(keys, params);
  std::shared_future<Outcome> future;
  std::promise<Outcome> promise;
  bool compute = false;
  std::uint64_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (it != entries_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second.lru);
      future = it->second.result;
    } else {
      compute = true;
      future = promise.get_future().share();
      lru_.push_front(key);
      id = ++computations_;
      entries_.emplace(key, Entry{future, lru_.begin(), id});
      while (entries_.size() > capacity_) {
        // Waiters on an evicted entry keep their own copy of its future.
        entries_.erase(lru_.back());
        lru_.pop_back();
      }
    }
  }
  if (compute) {
    auto result = std::make_shared<IntervalResult>();
    Status s;
    try {
      s = keys.key_b.empty() ? simulate_free_motion(*result, keys.key_a, keys.parent, params)
                             : simulate_interval(*result, keys, params);
    } catch (const std::bad_alloc&) {
      s = Status::error("simulate_interval: out of memory", StatusCode::OutOfMemory);
    } catch (const std::exception& e) {
      // Waiters must get an answer, never a broken promise.
      s = Status::error(std::string("simulate_interval: ") + e.what());
    }
    promise.set_value(Outcome(s, s ? std::shared_ptr<const IntervalResult>(std::move(result)) : nullptr));
    if (!s) {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = entries_.find(key);
      if (it != entries_.end() && it->second.id == id) {
        lru_.erase(it->second.lru);
        entries_.erase(it);
      }
    }
  }
  const Outcome& o = future.get();
  out = o.second;
  return o.first;
}

void IntervalCache::insert(const std::string& key, std::shared_ptr<const IntervalResult> result) {
  std::promise<Outcome> promise;
  promise.set_value(Outcome(Status::ok(), std::move(result)));
  std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.count(key)) return;
  lru_.push_front(key);
  entries_.emplace(key, Entry{promise.get_future().share(), lru_.begin(), 0});
  while (entries_.size() > capacity_) {
    entries_.erase(lru_.back());
    lru_.pop_back();
  }
}

size_t IntervalCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

size_t IntervalCache::computations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return computations_;
}

}  // namespace celfx::hair
