// SPDX-License-Identifier: Apache-2.0
#pragma once
// The torque track (thesis §3.1.31, eqs. 3.5-3.7): per joint j and frame T
// of a reference, the torque H that drives the measured motion.
//
// With s = 1 / fps the frame time and omega_T = (theta_T - theta_{T-1}) / s
// the angular velocity over the frame before T (§3.1.31's omega_T = theta_T
// - theta_{T-1}, per second here),
//
//   theta''_j(T) = ((theta_j(T+s) - theta_j(T)) / s - omega_j(T)) / s
//                = (theta_{T+1} - 2 theta_T + theta_{T-1}) / s^2   (eq. 3.5)
//   H_j(T)       = I_j theta''_j(T)                                (eqs. 3.6, 3.7)
//
// "the angular acceleration is constant between frames": theta''_j(T) holds
// over [T - s/2, T + s/2], where the velocity runs from the backward to the
// forward difference. Played back from those velocities (clone_motion.h)
// the angles are the measured ones up to s^2 theta'' / 8 at each frame, with
// no drift. Ends: the reference is taken at rest before frame 0 (theta_{-1}
// = theta_0), and the last frame keeps the acceleration of the one before.
//
// I_j is link j's moment of inertia about its inboard joint (its fulcrum,
// §3.1.22): the cylinder of eq. 3-13 as a thin rod, M h^2 / 3.
//
// Shapes: n joints (one per link, joint j at link j's inboard end, at
// normalised arc length fraction[j], fraction[0] = 0), F frames.

#include <vector>

#include <Eigen/Core>

#include "core/motion_clone/reference_angles.h"
#include "core/status.h"

namespace celfx::motion_clone {

/// Fewest reference frames a track is measured from (eq. 3.5 needs T - 1,
/// T and T + 1).
inline constexpr int kMinReferenceFrames = 3;

struct TorqueTrack {
  double fps = 24;
  double reference_length = 0;          ///< the reference lock's length on frame 0, px
  double radius = 2, density = 1;       ///< eq. 3-13's cylinder, as the inertias were made
  std::vector<double> fraction;         ///< n: normalised arc length of joint j
  std::vector<double> inertia;          ///< n: I_j about joint j
  std::vector<double> rest_angle;       ///< n: absolute link angles on frame 0
  std::vector<int> control_joints;      ///< joints kept (§3.1.32); empty: every joint
  std::vector<Eigen::VectorXd> torque;  ///< F frames of n torques H_j
  int joints() const { return int(fraction.size()); }
  int frames() const { return int(torque.size()); }
};

/// Torques of eqs. 3.5-3.7 from measured angles at `fps`. Fails on fewer
/// than kMinReferenceFrames frames, a bad fps, radius or density.
Status measure_torques(TorqueTrack& out, const ReferenceAngles& ref, double fps, double radius = 2.0,
                       double density = 1.0);

/// theta''_j(T) = H_j(T) / I_j: the track's angular accelerations.
Eigen::VectorXd track_acceleration(const TorqueTrack& track, int frame);

}  // namespace celfx::motion_clone
