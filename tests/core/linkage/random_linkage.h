// SPDX-License-Identifier: Apache-2.0
#pragma once
// A random linkage state for the dynamics tests (test_dynamics.cpp's
// chains, test_tree.cpp's trees): links of 3-40 px hanging from `parent`,
// a moving base, joint angles, rates, torques, external forces and
// armatures drawn from `rng` in a fixed order, so that a seed gives the
// same case on every platform.

#include <random>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/linkage/linkage.h"

namespace celfx::linkage::test_cases {

struct RandomLinkage {
  LinkTree tree;
  BaseState base;
  Eigen::VectorXd q, qd, tau, armature;
  std::vector<Force> f_ext;
};

/// parent[i] = i - 1: a serial chain of n links.
inline std::vector<int> serial_parents(int n) {
  std::vector<int> parent;
  for (int i = 0; i < n; ++i) parent.push_back(i - 1);
  return parent;
}

inline RandomLinkage random_linkage(std::mt19937& rng, const std::vector<int>& parent) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(3.0, 40.0);
  const int n = int(parent.size());
  RandomLinkage c;
  std::vector<double> lengths;
  for (int i = 0; i < n; ++i) lengths.push_back(len(rng));
  EXPECT_TRUE(make_cylinder_tree(c.tree, lengths, parent, 1.0 + 0.5 * (u(rng) + 1), 1.0));
  c.base.position = Vec2(200 * u(rng), 200 * u(rng));
  c.base.velocity = Vec2(100 * u(rng), 100 * u(rng));
  c.base.acceleration = Vec2(500 * u(rng), 500 * u(rng));
  c.base.angle = 3 * u(rng);
  c.base.angular_velocity = 2 * u(rng);
  c.base.angular_acceleration = 5 * u(rng);
  c.q.resize(n);
  c.qd.resize(n);
  c.tau.resize(n);
  c.armature.resize(n);
  for (int i = 0; i < n; ++i) {
    c.q(i) = 3 * u(rng);
    c.qd(i) = 4 * u(rng);
    c.tau(i) = 1e5 * u(rng);
    c.armature(i) = 50 * (u(rng) + 1);
    c.f_ext.push_back(Force(1e4 * u(rng), 1e3 * u(rng), 1e3 * u(rng)));
  }
  return c;
}

inline double relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

}  // namespace celfx::linkage::test_cases
