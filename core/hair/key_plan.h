// SPDX-License-Identifier: Apache-2.0
#pragma once
// The plans of one key's locks moved with no key B after them: Clone
// motion's cloned angles (core/motion_clone/reference_locks.h) and the free
// motion from the last key (free_motion.h, thesis §5.2's second case). The
// locks are rooted as key A's are in an interval (lockRoots, else the
// contour point nearest the anchor), meshed, and moved by each lock's
// motion; frame f of the plan is frame f of the motion, plan.frame_a the
// key, and the last frame's outlines the deformed ones. Rendered with
// render_at_time(..., clone = true): at and before the key the key itself,
// past the plan's last frame its last pose.

#include <functional>
#include <string>
#include <vector>

#include "core/hair/interval_plan.h"

namespace celfx::hair {

/// A key lock's linkage: its joints (render-scaled, root first; a forked
/// lock's in core/linkage/chain.h's tree convention, with `parent`, else
/// `parent` empty) and its half-width along each link (render-scaled).
struct KeyLockLinkage {
  std::vector<Vec2> joints;
  std::vector<int> parent;
  std::vector<double> radii;
};

/// Lock `lock`'s motion: `frames` + 1 poses (IntervalResult::joints, full
/// resolution, in its joints' order; `angles` as wanted) from its linkage
/// at the key (render-scaled by `scale`); and for a simulation (the free
/// motion) its interval_cache_key in `simulation_key` (the plan lock's,
/// which simulationCache stores), left empty otherwise. A failure is
/// reported prefixed with the lock's name.
using KeyLockMotion = std::function<Status(std::shared_ptr<const IntervalResult>& motion, std::string& simulation_key,
                                           const KeyLockLinkage& linkage, double scale, size_t lock)>;

/// The plan of `locks` (at `key_frame`, render-scaled) moved by `motion`
/// over `frames` (>= 1) frames: with params.forked_locks, a forked lock's
/// linkage is its tree (skeleton::lock_tree_joints), else its trunk. Fails
/// naming the frame, lock or parameter.
Status build_key_plan(IntervalPlan& plan, std::vector<KeyLock> locks, double key_frame, int frames,
                      const HairParams& params, const KeyLockMotion& motion);

/// The free motion of `locks` from `key_frame` over `frames` frames:
/// params.interval's fps, simulation and forcing (its forcing path, and the
/// anchor's params.head_path when not automatic, have frames + 1 points or
/// more: sample_interval_paths over key_frame .. key_frame + frames + 1 keeps
/// every frame the same in a longer run), params.impulses at frames after
/// the key. featureOversample is unused (there is no key B to select
/// frames for). The simulations are `cache`'s (IntervalCache::get with no
/// key B), so that build_plan_with_file stores and finds them.
Status build_free_plan(IntervalPlan& plan, std::vector<KeyLock> locks, double key_frame, int frames,
                       const HairParams& params, IntervalCache& cache);

/// The frames a free plan covering time t of a key at `key_frame` runs:
/// 24 doubled until t is within them (24, 48, 96, ...), so that a sequence
/// simulates O(its length) in all, and any frame rendered alone runs a
/// prefix of the same motion.
int free_plan_frames(double key_frame, double t);

}  // namespace celfx::hair
