// SPDX-License-Identifier: Apache-2.0
#pragma once
// The dense route to the same accelerations, O(n^3): the joint-space
// inertia by the composite-rigid-body algorithm, the bias forces by the
// recursive Newton-Euler algorithm (Featherstone 2008, Tables 6.2 and 5.1),
// and an LDLT solve. The reference that the ABA is tested and benchmarked
// against.

#include <vector>

#include <Eigen/Core>

#include "core/linkage/base_motion.h"
#include "core/linkage/kinematics.h"

namespace celfx::linkage {

/// M(q), n x n, symmetric positive definite.
Eigen::MatrixXd joint_space_inertia(const ChainKinematics& k);

/// Inverse dynamics: the torques that give accelerations qdd (RNEA); with
/// qdd = 0 they are the bias C(q, qd) - J^T f_ext.
Eigen::VectorXd inverse_dynamics(const ChainKinematics& k, const BaseMotion& base, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, const std::vector<Force>& f_ext);

/// qdd = (M + diag(armature))^-1 (tau - bias), by Eigen's LDLT; arguments
/// as articulated_body_forward_dynamics's.
void dense_forward_dynamics(Eigen::VectorXd& qdd, const ChainKinematics& k, const BaseMotion& base,
                            const Eigen::VectorXd& qd, const Eigen::VectorXd& tau, const std::vector<Force>& f_ext,
                            const Eigen::VectorXd& armature);

}  // namespace celfx::linkage
