// SPDX-License-Identifier: Apache-2.0
#pragma once
// LinkTree: the links of a hair lock's linkage, cylinders of constant
// radius (eq. 3-13), and where each hangs from — a tree, so that a forked
// lock (thesis Fig. 3-11) is one linkage.
//
// Topology, once for the whole module: link i hangs from link parent[i]
// (-1: from the base point), with parent[i] < i (topological order: every
// link after its parent). Link i's joint sits at the END of its parent link
// (at the base point for a root link), and q(i) is link i's angle relative
// to its parent link's direction (to the base angle for a root link). A
// serial chain is parent[i] = i - 1, and then every function of the module
// does exactly the arithmetic of the serial chain it had before the tree.
//
// Points, likewise once: a tree of n links has n + 1 points, point 0 the
// base point and point i + 1 the END of link i (so link i runs from point
// parent[i] + 1 to point i + 1). For a serial chain these are the joints,
// root first, as before.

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

struct LinkTree {
  std::vector<double> length;   ///< h_i, pixels, > 0
  std::vector<double> mass;     ///< M_i
  std::vector<double> inertia;  ///< about link i's centre, which is at length/2
  std::vector<int> parent;      ///< parent[i] < i, -1 for a link on the base
  int size() const { return int(length.size()); }
  /// Whether parent[i] == i - 1 for every link.
  bool is_serial() const;
};

/// A serial chain of links of the given lengths, all of `radius` and
/// `density` (parent[i] = i - 1).
Status make_cylinder_chain(LinkTree& tree, const std::vector<double>& lengths, double radius, double density);

/// A tree of links of the given lengths hanging from `parent` (same size;
/// parent[i] in [-1, i)), all of `radius` and `density`.
Status make_cylinder_tree(LinkTree& tree, const std::vector<double>& lengths, const std::vector<int>& parent,
                          double radius, double density);

/// Where the linkage's base is and how it moves: the root point of the lock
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

/// World points of the tree at joint angles q (q.size() == tree.size()):
/// n + 1, the base point first, then the end of each link (the convention
/// above; for a serial chain, its joints root first and the tip last).
std::vector<Vec2> joint_positions(const LinkTree& tree, const BaseState& base, const Eigen::VectorXd& q);

/// The serial chain and joint angles whose joint positions are `joints`
/// (>= 2 points, root first) relative to the base angle `base_angle`:
/// lengths are the distances between consecutive joints, q the turning
/// angles. Fails on coincident joints.
Status chain_from_joints(LinkTree& tree, Eigen::VectorXd& q, const std::vector<Vec2>& joints, double base_angle,
                         double radius, double density);

/// The tree and joint angles whose points are `points` (n + 1, the
/// convention above) with links hanging from `parent` (n): link i from
/// point parent[i] + 1 to point i + 1. Fails on a bad parent array or a
/// link of zero length. With parent[i] = i - 1 it is chain_from_joints.
Status tree_from_joints(LinkTree& tree, Eigen::VectorXd& q, const std::vector<Vec2>& points,
                        const std::vector<int>& parent, double base_angle, double radius, double density);

}  // namespace celfx::linkage
