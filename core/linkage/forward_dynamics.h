// SPDX-License-Identifier: Apache-2.0
#pragma once
// Forward dynamics of the link tree (chain.h) by Featherstone's articulated-body
// algorithm (§3.2.32; the thesis' Appendix A is missing, this is the
// standard ABA of Featherstone 2008, Table 7.1, in a world-fixed frame):
// three O(n) passes give the joint accelerations
//
//   qdd = (M(q) + diag(armature))^-1 (tau - C(q, qd) + J^T f_ext)
//
// without forming the joint-space inertia M. The armature term is what the
// simulator's implicit joint springs and dampers add (simulator.h).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/linkage/base_motion.h"
#include "core/linkage/kinematics.h"

namespace celfx::linkage {

/// Scratch space, sized on first use; reuse one per thread. Articulated
/// inertias are symmetric: six numbers each (a b c / d e / f of
/// [a b c; b d e; c e f]).
struct AbaWorkspace {
  std::vector<std::array<double, 6>> IA;
  std::vector<std::array<double, 3>> pA, c, U;
  std::vector<double> D, u;  ///< D holds 1 / D_i
  std::vector<std::array<double, 3>> a;  ///< link i's spatial acceleration (pass 3)
};

/// qdd for the tree in state `k` (chain_kinematics) with joint torques tau
/// and external forces f_ext on the links (spatial forces in the frame of
/// spatial2d.h; empty for none), armature added to each joint's inertia
/// (empty for none), on a base moving with `base` (gravity folded in).
/// Sizes: tau, qdd n; f_ext, armature n or 0.
void articulated_body_forward_dynamics(Eigen::VectorXd& qdd, const ChainKinematics& k, const BaseMotion& base,
                                       const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                       const std::vector<Force>& f_ext, const Eigen::VectorXd& armature,
                                       AbaWorkspace& ws);

}  // namespace celfx::linkage
