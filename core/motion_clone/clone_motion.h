// SPDX-License-Identifier: Apache-2.0
#pragma once
// Re-application of a torque track to a target lock (thesis §3.1.33-35):
//
//   I_j theta''_j = H_j(T) / L + k I_j (theta0_j - theta_j) - c I_j theta'_j     (eqs. 3-8, 3-9)
//
// per joint j of the TARGET, integrated by classic RK4 (eq. 3.4) on the
// state (theta, theta') with `substeps` steps per half frame.
//
// Choices the thesis leaves open, written down here:
//  - Mapping: the target's joint j sits at normalised arc length u_j of its
//    own lock; the reference's profile theta'' = H / I is linearly
//    interpolated there along the reference's fractions (different joint
//    counts are fine). I_j is thus the reference's inertia at the same
//    arc length, so the target inherits the reference's accelerations and
//    its length acts only through L (its own I would grow as h^3 and make
//    a longer lock far stiffer, against §3.1.33's "longer moves softer").
//  - L defaults to reference_length / target_length (a lock twice as long
//    is twice as soft, a shorter one harder: §3.1.33); L = 1 on the same
//    lock. Larger L: harder (smaller amplitude, exactly 1/L with k fixed).
//  - Restoring force: eq. 3-9 prints -k (theta0 - theta), which pushes AWAY
//    from the rest angle; the text calls it a restoring, spring-like force
//    keeping the hairstyle, so the sign here restores: +k (theta0 - theta).
//    k is per unit inertia (s^-2; sqrt(k) is the angular frequency of the
//    spring), so one k suits every link size, as core/linkage scales its
//    springs by h^3. theta0 is the target's rest (key) angles.
//  - Damping c = 2 zeta sqrt(k) (zeta = damping_ratio, default 1: critical),
//    so the lock settles back to its style instead of ringing forever; zeta
//    = 0 is eq. 3-9 as printed. With k = 0 there is no damping either.
//  - Timing: H(T) holds over [T - s/2, T + s/2] (torque_track.h); the target
//    starts at rest at theta0 at t = -s/2 and frame T is the state at t = T s.
//    With L = 1, k = 0 on the reference lock itself the measured angles come
//    back to within s^2 |theta''| / 8 (RK4 is exact for a constant
//    acceleration; there is no drift).
// Shapes: the target has n_t links; rest_angle n_t absolute angles; the
// result F frames (the track's) of n_t absolute angles.

#include <vector>

#include <Eigen/Core>

#include "core/algo/same_bits.h"
#include "core/motion_clone/torque_track.h"
#include "core/status.h"

namespace celfx::motion_clone {

struct CloneParams {
  double stiffness = 0;      ///< L of eq. 3-8; <= 0: reference_length / target length
  double restoring = 0;      ///< k of eq. 3-9, s^-2 (per unit inertia); 0: none
  double damping_ratio = 1;  ///< zeta, c = 2 zeta sqrt(k)
  int substeps = 4;          ///< RK4 steps per half frame
};
/// Member by member, doubles bit for bit (a cache key's): a new member must be added here.
inline bool operator==(const CloneParams& x, const CloneParams& y) {
  return same_bits(x.stiffness, y.stiffness) && same_bits(x.restoring, y.restoring) &&
         same_bits(x.damping_ratio, y.damping_ratio) && x.substeps == y.substeps;
}

struct CloneTarget {
  std::vector<double> lengths;  ///< n_t link lengths, px
  Eigen::VectorXd rest_angle;   ///< n_t absolute link angles, theta0 of eq. 3-9
};

struct ClonedMotion {
  std::vector<Eigen::VectorXd> angles;  ///< F frames of n_t absolute link angles
  double stiffness = 1;                 ///< the L used
};

/// The target's normalised arc length of each joint (link j's inboard end).
std::vector<double> joint_fractions(const std::vector<double>& lengths);

/// The track's accelerations theta'' = H / I of frame T resampled at the
/// target's joint fractions `at` (linear along the reference's fractions,
/// the ends held beyond them).
Eigen::VectorXd resample_acceleration(const TorqueTrack& track, int frame, const std::vector<double>& at);

/// The target's motion under the track. Fails on a bad track (fewer than
/// kMinReferenceFrames frames, sizes), a bad target or parameters.
Status clone_motion(ClonedMotion& out, const TorqueTrack& track, const CloneTarget& target,
                    const CloneParams& params = {});

/// Joint positions (n_t + 1, the root first) of a target of `lengths` at
/// absolute angles `angles`, from `root`.
std::vector<Eigen::Vector2d> chain_points(const Eigen::Vector2d& root, const std::vector<double>& lengths,
                                          const Eigen::VectorXd& angles);

}  // namespace celfx::motion_clone
