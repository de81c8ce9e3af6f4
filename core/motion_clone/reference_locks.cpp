// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/reference_locks.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/hair/key_plan.h"
#include "core/skeleton/skeleton.h"

namespace celfx::motion_clone {
namespace {

std::string reference_lock_name(size_t i) { return "Reference lock " + std::to_string(i + 1); }

Vec2 box_centre(const KeyLock& l) {
  const Roi& b = l.mask.bounds();
  return Vec2(0.5 * (b.x1 + b.x2), 0.5 * (b.y1 + b.y2));
}

double box_diagonal(const KeyLock& l) {
  const Roi& b = l.mask.bounds();
  return std::hypot(double(b.width()), double(b.height()));
}

// For each tracked lock (its last-seen drawing), the index of its region
// among `found`, or -1: by overlap (hair::match_by_overlap, as keys are matched);
// then a lock that overlaps none takes the nearest unclaimed region whose
// box centre lies within the lock's box diagonal (a thin blade that moved
// past itself in one frame).
std::vector<int> follow_locks(const std::vector<KeyLock>& tracked, const std::vector<KeyLock>& found) {
  std::vector<int> of = hair::match_by_overlap(hair::lock_overlaps(tracked, found));
  std::vector<char> claimed(found.size(), 0);
  for (int j : of)
    if (j >= 0) claimed[size_t(j)] = 1;
  for (size_t i = 0; i < tracked.size(); ++i) {
    if (of[i] >= 0) continue;
    double best = box_diagonal(tracked[i]);
    for (size_t j = 0; j < found.size(); ++j) {
      if (claimed[j]) continue;
      const double d = (box_centre(found[j]) - box_centre(tracked[i])).norm();
      if (d < best) best = d, of[i] = int(j);
    }
    if (of[i] >= 0) claimed[size_t(of[i])] = 1;
  }
  return of;
}

// "frames 7-9" / "frame 7" of the runs in `held` (sequence indices).
std::string held_warning(const std::string& lock, const std::vector<int>& held, double first) {
  std::string runs;
  size_t n_runs = 0;
  for (size_t i = 0; i < held.size();) {
    size_t j = i;
    while (j + 1 < held.size() && held[j + 1] == held[j] + 1) ++j;
    runs += std::string(runs.empty() ? "" : ", ") + hair::frame_name(first + held[i]) +
            (j > i ? "-" + hair::frame_name(first + held[j]) : "");
    ++n_runs;
    i = j + 1;
  }
  return lock + " is missing on frame" + (held.size() > 1 ? "s " : " ") + runs +
         ": its angles are held from the frame before" + (n_runs > 1 ? " each run" : "") +
         " (a jump where it reappears drives the clone as a sudden torque)";
}

}  // namespace

Status measure_reference(std::vector<TorqueTrack>& tracks, std::vector<std::string>& warnings,
                         const std::vector<const ConstImageView*>& frames, double first, const ReferenceParams& p) {
  tracks.clear();
  warnings.clear();
  const int F = int(frames.size());
  if (F < kMinReferenceFrames)
    return Status::bad_input("Reference: " + std::to_string(F) + " frame" + (F == 1 ? "" : "s") + " (from frame " +
                             hair::frame_name(first) + "); measuring a motion needs at least " +
                             std::to_string(kMinReferenceFrames) +
                             " (the acceleration of eq. 3.5 takes a frame before and after)");
  if (!frames[0]) return Status::bad_input("Reference: no image at its first frame " + hair::frame_name(first));
  std::vector<KeyLock> locks0;
  if (Status s = hair::split_locks(locks0, *frames[0], first); !s) return Status::error("Reference: " + s.message(), s.code());
  if (locks0.empty())
    return Status::bad_input("Reference frame " + hair::frame_name(first) +
                             " has no lock (its alpha is empty): the motion is measured from the first frame's locks");
  const double scale = p.render_scale > 0 ? p.render_scale : 1.0;
  const size_t nl = locks0.size();
  // Per lock and frame its skeleton (null: missing there).
  std::vector<std::vector<std::unique_ptr<skeleton::Skeleton>>> skel(nl);
  std::vector<KeyLock> last_seen = locks0;
  std::vector<Vec2> last_root(nl, Vec2(0, 0));
  for (size_t l = 0; l < nl; ++l) skel[l].resize(size_t(F));
  for (int t = 0; t < F; ++t) {
    const double frame = first + t;
    std::vector<KeyLock> found;
    if (frames[size_t(t)])
      if (Status s = hair::split_locks(found, *frames[size_t(t)], frame); !s)
        return Status::error("Reference: " + s.message(), s.code());
    std::vector<int> of(nl);
    if (t == 0) {
      for (size_t l = 0; l < nl; ++l) of[l] = int(l);
    } else {
      of = follow_locks(last_seen, found);
    }
    // The head's place on the first frame, before the loop hands its locks on.
    const Vec2 top = t == 0 && p.auto_anchor ? hair::top_centre(found) : p.anchor;
    for (size_t l = 0; l < nl; ++l) {
      if (of[l] < 0) continue;
      KeyLock& lock = found[size_t(of[l])];
      const std::string name = reference_lock_name(l) + " on frame " + hair::frame_name(frame);
      if (Status s = hair::check_lock_interior(lock, name); !s) {
        if (t == 0) return s;
        continue;  // a sliver of the lock: missing here
      }
      // The first frame's root is the contour point nearest the head (the
      // top centre of its locks, or Reference Anchor); a later frame's the
      // contour point nearest the root the lock had where it was last seen,
      // so that the root slides with the lock as a head moves. (Mapping the
      // first frame's root onto each frame, as key B's is, put the root at
      // the tip on a frame whose trunk grew from the other end.)
      const Vec2 near = t == 0 ? top : last_root[l];
      hair::SkeletonRoot root{std::nullopt, near, nullptr, false};
      auto s_t = std::make_unique<skeleton::Skeleton>();
      if (Status s = hair::rooted_skeleton(*s_t, lock, root, p.joint_count, scale); !s)
        return Status::bad_input(name + ": skeleton: " + s.message());
      if (s_t->trunk.size() < 2 || (t == 0 && s_t->joints.size() < 2))
        return Status::bad_input(name + " is too small for a linkage (its skeleton has under two points)");
      last_root[l] = s_t->root;
      skel[l][size_t(t)] = std::move(s_t);
      last_seen[l] = std::move(lock);
    }
  }
  for (size_t l = 0; l < nl; ++l) {
    std::vector<const skeleton::Skeleton*> per_frame;
    for (const auto& s : skel[l]) per_frame.push_back(s.get());
    ReferenceAngles angles;
    if (Status s = measure_reference_angles(angles, per_frame); !s)
      return Status::error(reference_lock_name(l) + ": " + s.message(), s.code());
    if (!angles.held_frames.empty()) warnings.push_back(held_warning(reference_lock_name(l), angles.held_frames, first));
    // The inertias and the reference length in full-resolution pixels.
    for (double& h : angles.fit.lengths) h /= scale;
    angles.fit.total_length /= scale;
    TorqueTrack track;
    if (Status s = measure_torques(track, angles, p.fps, p.radius, p.density); !s)
      return Status::error(reference_lock_name(l) + ": " + s.message(), s.code());
    tracks.push_back(std::move(track));
  }
  return Status::ok();
}

Status apply_control_settings(TorqueTrack& track, const CloneSettings& s, const std::string& which) {
  std::vector<int> control;
  Status st = Status::ok();
  if (!s.control_joints.empty())
    st = control_joints_explicit(control, track.joints(), s.control_joints);
  else if (s.control_count > 0)
    st = control_joints_by_count(control, track.joints(), s.control_count);
  else
    return Status::ok();  // every joint: the track as measured
  if (!st) {
    const char* param = s.control_joints.empty() ? "controlPoints" : "controlJoints";
    return Status::error(std::string(param) + ": " + which + ": " + st.message() + " (a linkage of " +
                             std::to_string(track.joints() + 1) + " Joints has " + std::to_string(track.joints()) +
                             " torque joints, one per link)",
                         st.code());
  }
  if (Status a = apply_control_points(track, control); !a)
    return Status::error(which + ": " + a.message(), a.code());
  return Status::ok();
}

Status build_clone_plan(IntervalPlan& plan, std::vector<KeyLock> locks, double key_frame,
                        const std::vector<TorqueTrack>& tracks, const CloneSettings& s,
                        const HairParams& params) {
  plan = IntervalPlan();
  if (locks.empty()) return Status::bad_input("key frame " + hair::frame_name(key_frame) + " has no lock (its alpha is empty)");
  if (tracks.empty()) return Status::bad_input("no torque track to clone");
  const int F = tracks[0].frames();
  for (const auto& t : tracks)
    if (t.frames() != F) return Status::bad_input("torque tracks of different lengths");
  if (s.reference_lock > int(tracks.size()))
    return Status::bad_param("referenceLock: " + std::to_string(s.reference_lock) + ", but the reference has " +
                             std::to_string(tracks.size()) + " lock" + (tracks.size() == 1 ? "" : "s"));
  if (s.reference_lock < 0) return Status::bad_param("referenceLock: negative");
  // A reference lock's track is a chain's: a forked key lock clones along its trunk.
  HairParams serial = params;
  serial.forked_locks = false;
  return hair::build_key_plan(
      plan, std::move(locks), key_frame, F - 1, serial,
      [&](std::shared_ptr<const hair::IntervalResult>& out, std::string&, const hair::KeyLockLinkage& linkage,
          double scale, size_t i) {
        const std::vector<Vec2>& joints = linkage.joints;  // serial: clone_plan turns forks off
        // The target in full-resolution pixels: link lengths and rest angles.
        CloneTarget target;
        const size_t links = joints.size() - 1;
        target.rest_angle.resize(Eigen::Index(links));
        for (size_t j = 0; j < links; ++j) {
          const Vec2 d = (joints[j + 1] - joints[j]) / scale;
          target.lengths.push_back(d.norm());
          target.rest_angle(Eigen::Index(j)) = std::atan2(d.y(), d.x());
        }
        const size_t which = s.reference_lock > 0 ? size_t(s.reference_lock - 1) : std::min(i, tracks.size() - 1);
        ClonedMotion cloned;
        if (Status st = clone_motion(cloned, tracks[which], target, s.clone); !st) return st;
        const Eigen::Vector2d root_px = joints.front() / scale;
        auto motion = std::make_shared<hair::IntervalResult>();
        for (const Eigen::VectorXd& a : cloned.angles) {
          motion->joints.push_back(chain_points(root_px, target.lengths, a));
          motion->angles.push_back(a);
        }
        out = std::move(motion);
        return Status::ok();
      });
}

}  // namespace celfx::motion_clone
