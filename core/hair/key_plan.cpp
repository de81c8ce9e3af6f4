// SPDX-License-Identifier: Apache-2.0
#include "core/hair/key_plan.h"

#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "core/algo/parallel.h"
#include "core/hair/free_motion.h"
#include "core/skeleton/lock_tree.h"
#include "core/skeleton/skeleton.h"

namespace celfx::hair {

namespace {

// The key lock's linkage from its skeleton: the trunk's joints, or with
// `forks` its tree.
Status key_lock_linkage(KeyLockLinkage& out, const skeleton::Skeleton& sk, bool forks) {
  out = KeyLockLinkage{};
  skeleton::LockTree tree;
  if (forks) {
    if (Status s = skeleton::lock_tree_joints(tree, sk); !s) return s;
  }
  if (!forks || tree.branches.empty()) {
    out.joints.assign(sk.joints.begin(), sk.joints.end());
    out.radii = skeleton::link_radii(sk);
    return Status::ok();
  }
  out.joints.assign(tree.points.begin(), tree.points.end());
  out.parent = tree.parent;
  out.radii = skeleton::tree_link_radii(sk, tree);
  return Status::ok();
}

}  // namespace

Status build_key_plan(IntervalPlan& plan, std::vector<KeyLock> locks, double key_frame, int frames,
                      const HairParams& params, const KeyLockMotion& motion) {
  plan = IntervalPlan();
  if (locks.empty()) return Status::bad_input("key frame " + frame_name(key_frame) + " has no lock (its alpha is empty)");
  if (frames < 1) return Status::bad_param("a key's motion needs one frame or more");
  plan.frame_a = key_frame;
  plan.frames = frames;
  plan.frame_b = key_frame + frames;
  plan.scale = params.render_scale > 0 ? params.render_scale : 1.0;
  plan.arap.iterations = params.arap_iterations;
  const double scale = plan.scale;
  const bool path = !params.auto_anchor && !params.head_path.empty();
  const Vec2 anchor = params.auto_anchor ? top_centre(locks) : path ? params.head_path.front() : params.anchor;
  auto lock_id = [&](size_t i) { return locks[i].name.empty() ? std::to_string(i + 1) : locks[i].name; };
  {
    std::vector<std::string> ids;
    for (size_t i = 0; i < locks.size(); ++i) ids.push_back(lock_id(i));
    if (Status st = check_lock_roots(params.roots, ids, "key frame " + frame_name(key_frame)); !st) return st;
  }
  // Each lock on its own (skeleton, motion, mesh) on up to params.threads
  // threads; the first failing lock in stacking order on any count.
  std::vector<std::unique_ptr<IntervalPlan::Lock>> built(locks.size());
  auto build_lock = [&](size_t i) -> Status {
    const KeyLock& key = locks[i];
    const std::string name = lock_name(key, i, key_frame);
    if (Status st = check_lock_interior(key, name); !st) return st;
    const LockRoot* given = given_root(params.roots, lock_id(i), key_frame);
    if (Status st = check_root_on_lock(given, key, i, key_frame, scale); !st) return st;
    skeleton::Skeleton sk;
    SkeletonRoot root{given ? std::optional<Vec2>(given->at) : std::nullopt, anchor, nullptr, false};
    if (Status st = rooted_skeleton(sk, key, root, params.joint_count, scale); !st)
      return Status::bad_input(name + ": skeleton: " + st.message());
    if (sk.joints.size() < 2) return Status::bad_input(name + " is too small for a linkage (its skeleton has under two points)");
    KeyLockLinkage linkage;
    if (Status st = key_lock_linkage(linkage, sk, params.forked_locks); !st)
      return Status::bad_input(name + ": " + st.message());
    const std::vector<Vec2>& joints = linkage.joints;

    std::shared_ptr<const IntervalResult> moved;
    std::string simulation_key;
    if (Status st = motion(moved, simulation_key, linkage, scale, i); !st)
      return Status::error(name + ": " + st.message(), st.code());
    if (!moved) return Status::error(name + ": no motion");
    if (moved->joints.size() != size_t(frames) + 1)
      return Status::error(name + ": its motion has " + std::to_string(moved->joints.size()) + " poses for " +
                           std::to_string(frames + 1) + " frames");

    auto lock = std::make_unique<IntervalPlan::Lock>();
    lock->key_a_joints = joints;
    if (Status st = init_lock_mesh(*lock, key, params.mesh_spacing); !st)
      return Status::bad_input(name + ": " + st.message());
    lock->id = lock_id(i);
    for (const Vec2& q : moved->joints.back()) lock->key_b_joints.push_back(q * scale);
    lock->motion = moved;
    if (!simulation_key.empty()) {  // a simulation: what simulationCache stores
      lock->simulation = moved;
      lock->simulation_key = std::move(simulation_key);
    }
    lock->key = std::make_shared<const KeyLock>(std::move(locks[i]));
    built[i] = std::move(lock);
    return Status::ok();
  };
  const int threads = std::max(1, params.threads);
  if (Status st = parallel_for_each(int(locks.size()), threads, [&](int i) { return build_lock(size_t(i)); }); !st)
    return st;
  for (auto& lock : built) plan.locks.push_back(std::move(lock));
  // The last frame's outlines are the deformed ones (there is no key B).
  return parallel_for_each(int(plan.locks.size()), threads, [&](int l) {
    return deformed_contour(plan.locks[size_t(l)]->key_b_contour, plan, size_t(l), plan.frames);
  });
}

Status build_free_plan(IntervalPlan& plan, std::vector<KeyLock> locks, double key_frame, int frames,
                       const HairParams& params, IntervalCache& cache) {
  const bool path = !params.auto_anchor && !params.head_path.empty();
  if (path && params.head_path.size() < size_t(frames) + 1)
    return Status::bad_param("anchor: " + std::to_string(params.head_path.size()) + " positions for the " +
                             std::to_string(frames + 1) + " frames after key frame " + frame_name(key_frame));
  return build_key_plan(plan, std::move(locks), key_frame, frames, params,
                        [&](std::shared_ptr<const IntervalResult>& out, std::string& simulation_key,
                            const KeyLockLinkage& linkage, double scale, size_t) {
                          LockKeys keys;  // no key B: the free motion (IntervalCache::get)
                          for (const Vec2& p : linkage.joints) keys.key_a.push_back(p / scale);
                          keys.parent = linkage.parent;
                          const std::vector<Vec2>& key = keys.key_a;
                          IntervalParams ip = params.interval;
                          ip.frames = frames;
                          ip.head.clear();
                          if (path)
                            for (const Vec2& h : params.head_path) ip.head.push_back(h / scale);
                          if (ip.collider)
                            for (double r : linkage.radii) ip.contact_radius.push_back(r / scale);
                          if (Status s = lock_impulses(ip.impulses, params.impulses, int(key.size()) - 1, ip.fps, "it");
                              !s)
                            return s;
                          simulation_key = interval_cache_key(keys, ip);
                          return cache.get(out, keys, ip);
                        });
}

int free_plan_frames(double key_frame, double t) {
  const double after = std::ceil(t - key_frame);
  int frames = 24;
  while (frames < after && frames < (1 << 24)) frames *= 2;
  return frames;
}

}  // namespace celfx::hair
