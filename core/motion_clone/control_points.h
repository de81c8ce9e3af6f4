// SPDX-License-Identifier: Apache-2.0
#pragma once
// Control points (thesis §3.1.32, Figs. 3-5, 3-6): the torques of a track
// kept only at the joints the animator picks, the root (joint 0) and the tip
// (joint n - 1) always among them, and at every other joint interpolated
// along the chain by a natural cubic spline through the kept ones,
//
//   H_j(T) = S_T(fraction_j),  S_T the natural cubic spline through
//            (fraction_c, H_c(T)) for the control joints c,
//
// (two control points: the straight line between them). Where the control
// points sit sets the hardness of the cloned motion: dense near the root and
// sparse near the tip (Fig. 3-6 a) the motion is harder than the original,
// sparse near the root and dense near the tip (Fig. 3-6 b) softer — the
// spline across a long sparse stretch smooths away the torques that bend
// the chain there (tests/core/motion_clone/test_control_points.cpp measures
// it on a simulated lock).

#include <vector>

#include "core/motion_clone/torque_track.h"
#include "core/status.h"

namespace celfx::motion_clone {

/// `count` control joints of a chain of `joints`, spread evenly in joint
/// index (rounded), the root and the tip included. Fails when count < 2 or
/// when the lock has fewer joints than `count`.
Status control_joints_by_count(std::vector<int>& out, int joints, int count);

/// The animator's explicit joints, sorted, duplicates dropped, the root and
/// the tip added. Fails naming a joint outside [0, joints) (a lock with
/// fewer joints than the animator's picks), and on a lock of < 2 joints.
Status control_joints_explicit(std::vector<int>& out, int joints, const std::vector<int>& picked);

/// Values at `at` of the natural cubic spline through (x_i, y_i), x strictly
/// increasing, >= 2 points (2: the line); outside [x_0, x_last] the end
/// pieces are extended linearly.
std::vector<double> natural_cubic_spline(const std::vector<double>& x, const std::vector<double>& y,
                                         const std::vector<double>& at);

/// Keeps `track`'s torques at `control` (from the two functions above: sorted,
/// root and tip included) and splines the others, every frame; records
/// control in track.control_joints. Fails on a bad control list.
Status apply_control_points(TorqueTrack& track, const std::vector<int>& control);

}  // namespace celfx::motion_clone
