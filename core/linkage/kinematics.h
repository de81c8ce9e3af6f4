// SPDX-License-Identifier: Apache-2.0
#pragma once
// Kinematics of the link tree (chain.h) in the spatial frame of
// spatial2d.h: where each joint and centre of mass is, each joint's axis,
// each link's velocity. Both forward dynamics (ABA and the dense solve) and
// the external forces (wind) start from it. Every vector has one entry per
// link, in the tree's order; joint i is link i's inboard end (the end of
// link parent[i], or the base point).

#include <vector>

#include <Eigen/Core>

#include "core/linkage/base_motion.h"
#include "core/linkage/chain.h"

namespace celfx::linkage {

struct ChainKinematics {
  std::vector<int> parent;           ///< the tree's parent[] (chain.h), copied
  std::vector<double> angle;         ///< link i's absolute angle
  std::vector<Vec2> joint;           ///< joint i, relative to the base point
  std::vector<Vec2> com;             ///< link i's centre of mass, same frame
  std::vector<Vec2> direction;       ///< unit vector along link i
  std::vector<Motion> axis;          ///< S_i, revolute about joint i
  std::vector<Motion> velocity;      ///< v_i, spatial velocity of link i
  std::vector<SpatialInertia> inertia;  ///< I_i about the origin
};

/// Fills `k` for joint angles q and rates qd (both tree.size()) on a base
/// at angle base.angle moving with `base_velocity`. Allocates only when the
/// tree grows.
void chain_kinematics(ChainKinematics& k, const LinkTree& tree, double base_angle, const Motion& base_velocity,
                      const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace celfx::linkage

namespace celfx::linkage {

/// Kinetic energy, sum of v_i . I_i v_i / 2, of the linkage in state `k`.
double kinetic_energy(const ChainKinematics& k);

}  // namespace celfx::linkage
