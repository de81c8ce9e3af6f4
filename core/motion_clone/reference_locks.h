// SPDX-License-Identifier: Apache-2.0
#pragma once
// HairInbetween's Clone motion mode (thesis §3.1, §5.1), glue over
// core/motion_clone:
//
//  reference frames -> locks (alpha regions of the first frame, followed
//  through the frames by overlap) -> each frame's skeleton, rooted as a key's
//  (core/hair/lock_roots.h rooted_skeleton) -> a torque track per reference lock
//  (measure_reference_angles, measure_torques)
//
//  one key -> its locks (the targets) -> skeletons and rest angles -> the
//  cloned angles (control points, eqs. 3-8 and 3-9) -> the joints of every
//  frame, drawn by the in-betweens' ARAP rendering: an IntervalPlan whose
//  interval is the track's frames (frame_a the key, frames = F - 1).
//
// The root of a target lock stays where the key has it. Pixels are
// render-scaled, canonical (y up); tracks and the simulation are in
// full-resolution pixels, so a proxy render measures the same track.
// Nothing here knows the host.

#include <string>
#include <vector>

#include "core/algo/same_bits.h"
#include "core/motion_clone/motion_clone.h"
#include "core/hair/interval_plan.h"

namespace celfx::motion_clone {

// The in-betweens' locks and plans (core/hair), which Clone motion drives.
using hair::HairParams;
using hair::IntervalPlan;
using hair::KeyLock;
using hair::Vec2;

struct ReferenceParams {
  int joint_count = 8;      ///< joints of each reference lock's linkage (the tracks then have joint_count - 1 joints)
  bool auto_anchor = true;  ///< the head: the top centre of each frame's locks
  Vec2 anchor{0, 0};        ///< otherwise this point (render-scaled), on every frame
  double render_scale = 1;
  double fps = 24;
  double radius = 2, density = 1;  ///< eq. 3-13's cylinder of the track's inertias
};
/// Member by member, doubles bit for bit (a cache key's): a new member must be added here.
inline bool operator==(const ReferenceParams& x, const ReferenceParams& y) {
  return x.joint_count == y.joint_count && x.auto_anchor == y.auto_anchor && same_bits(x.anchor.x(), y.anchor.x()) &&
         same_bits(x.anchor.y(), y.anchor.y()) && same_bits(x.render_scale, y.render_scale) &&
         same_bits(x.fps, y.fps) && same_bits(x.radius, y.radius) && same_bits(x.density, y.density);
}

/// The torque track of every lock of a reference sequence: `frames[i]` is
/// frame `first + i` (null: the host has no image there: every lock is
/// missing). The locks are the first frame's alpha regions in reading order;
/// on each later frame a lock is the region overlapping it most where it
/// was last seen (else the nearest unclaimed one within its size), or
/// missing: its angles are then held, and one warning per run of missing
/// frames names them. Fails naming the frame when the first has no lock or
/// a skeleton cannot be grown, and on fewer than 3 frames.
Status measure_reference(std::vector<TorqueTrack>& tracks, std::vector<std::string>& warnings,
                         const std::vector<const ConstImageView*>& frames, double first, const ReferenceParams& p);

struct CloneSettings {
  int control_count = 0;            ///< control points spread evenly; 0: every joint
  std::vector<int> control_joints;  ///< explicit control joints (the root and tip added); non-empty: count unused
  CloneParams clone;  ///< L, k, damping
  int reference_lock = 0;           ///< 0: target lock i takes track i (the last for the rest); k >= 1: track k for all
};

/// The track with `s`'s control points applied (apply_control_points);
/// `which` names the track in errors ("reference lock 1").
Status apply_control_settings(TorqueTrack& track, const CloneSettings& s, const std::string& which);

/// The plan of the cloned motion: the key's `locks` (at `key_frame`,
/// rooted as key A's locks are: lockRoots, else the contour point nearest
/// the anchor), lock i driven by its track (CloneSettings::reference_lock;
/// control points already applied). plan.frame_a = key_frame, plan.frames =
/// the track's frames - 1 (every track has the same count); frame f of the
/// plan is frame f of the tracks. Fails naming the lock or the parameter.
Status build_clone_plan(IntervalPlan& plan, std::vector<KeyLock> locks, double key_frame,
                        const std::vector<TorqueTrack>& tracks, const CloneSettings& s,
                        const HairParams& params);

}  // namespace celfx::motion_clone
