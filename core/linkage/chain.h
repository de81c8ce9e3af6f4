// SPDX-License-Identifier: Apache-2.0
#pragma once
// SerialChain: the links of a hair lock's linkage, cylinders of constant
// radius (eq. 3-13), and their kinematics.

#include <vector>

#include <Eigen/Core>

#include "core/linkage/spatial2d.h"
#include "core/status.h"

namespace celfx::linkage {

/// Mass and rotational inertia of a cylindrical link (eq. 3-13): M = rho pi
/// r^2 h, and about its centre, for rotation in the plane (the cylinder's
/// axis lies in the plane), M h^2 / 12 — the thesis' thin-rod value.
struct LinkInertia {
  double mass = 0;
  double inertia = 0;  ///< about the centre of mass
};
LinkInertia cylinder_link_inertia(double length, double radius, double density);

struct SerialChain {
  std::vector<double> length;   ///< h_i, pixels, > 0
  std::vector<double> mass;     ///< M_i
  std::vector<double> inertia;  ///< about link i's centre, which is at length/2
  int size() const { return int(length.size()); }
};

/// A chain of links of the given lengths, all of `radius` and `density`.
Status make_cylinder_chain(SerialChain& chain, const std::vector<double>& lengths, double radius, double density);

/// Where the chain's base is and how it moves: the root point of the lock
/// and the base's angle (q measures from it), with their first and second
/// time derivatives (a moving head, §3.2.31).
struct BaseState {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};
  Vec2 acceleration{0, 0};
  double angle = 0;
  double angular_velocity = 0;
  double angular_acceleration = 0;
};

/// Joint positions (world) of the chain at joint angles q: n + 1 points,
/// the base point first and the tip of the last link last. q.size() ==
/// chain.size().
std::vector<Vec2> joint_positions(const SerialChain& chain, const BaseState& base, const Eigen::VectorXd& q);

/// The chain and joint angles whose joint positions are `joints` (>= 2
/// points, root first) relative to the base angle `base_angle`: lengths are
/// the distances between consecutive joints, q the turning angles. Fails on
/// coincident joints.
Status chain_from_joints(SerialChain& chain, Eigen::VectorXd& q, const std::vector<Vec2>& joints, double base_angle,
                         double radius, double density);

}  // namespace celfx::linkage
