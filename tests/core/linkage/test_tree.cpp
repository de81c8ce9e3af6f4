// SPDX-License-Identifier: Apache-2.0
// Tree linkages (forked locks, Fig. 3-11): the ABA against the dense solve
// (CRBA + RNEA + LDLT) on random trees of several shapes; facts of the
// physics that hold whatever the code (the branches of a fork decouple in
// the joint-space inertia; links hanging side by side from a still base are
// independent pendulums); a serial chain through the tree path giving
// bitwise the serial results, pinned to values of the serial code before
// the tree (ffab658); the points convention and its round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/linkage/linkage.h"
#include "random_linkage.h"

using namespace celfx;
using namespace celfx::linkage;

namespace {

// The parent arrays of the shapes tested: a Y (trunk, then two branches
// from its end), a trunk with three branches (from its end, its middle and
// one from the first branch's middle), a star (every branch on the base),
// and random parents.
std::vector<int> shape_parents(int shape, int n, std::mt19937& rng) {
  std::vector<int> parent(static_cast<size_t>(n));
  switch (shape) {
    case 0: {  // Y: trunk t, then two branches from link t - 1
      const int t = std::max(1, n / 3), b1 = (n - t + 1) / 2;
      for (int i = 0; i < n; ++i) parent[size_t(i)] = i - 1;
      if (t < n) parent[size_t(t)] = t - 1;
      if (t + b1 < n) parent[size_t(t + b1)] = t - 1;
      break;
    }
    case 1: {  // trunk of about n/4, three branches
      const int t = std::max(1, n / 4);
      for (int i = 0; i < n; ++i) parent[size_t(i)] = i - 1;
      const int r = n - t, b = std::max(1, r / 3);
      if (t < n) parent[size_t(t)] = t - 1;                  // branch 1 from the trunk's end
      if (t + b < n) parent[size_t(t + b)] = t / 2;          // branch 2 from the trunk's middle
      if (t + 2 * b < n) parent[size_t(t + 2 * b)] = t + b / 2;  // branch 3 from branch 1
      break;
    }
    case 2: {  // star: k strands from the base
      const int k = std::min(n, 4);
      int start = 0;
      for (int s = 0; s < k; ++s) {
        const int len = (n - start) / (k - s);
        for (int i = 0; i < len; ++i) parent[size_t(start + i)] = i == 0 ? -1 : start + i - 1;
        start += len;
      }
      break;
    }
    default:
      for (int i = 0; i < n; ++i) parent[size_t(i)] = std::uniform_int_distribution<int>(-1, i - 1)(rng);
  }
  return parent;
}

using test_cases::RandomLinkage;
using test_cases::relative_error;

bool is_ancestor(const std::vector<int>& parent, int a, int j) {
  for (int i = j; i >= 0; i = parent[size_t(i)])
    if (i == a) return true;
  return false;
}

}  // namespace

// ABA and the dense solve agree to 1e-9 (relative) on random trees of each
// shape, 2 to 20 links, with moving bases, external forces and armature
// (every other case without the last two).
TEST(TreeDynamics, AbaMatchesDenseSolve) {
  std::mt19937 rng(31);
  AbaWorkspace ws;
  for (int shape = 0; shape < 4; ++shape) {
    for (int trial = 0; trial < 60; ++trial) {
      const int n = 2 + trial % 19;
      const std::vector<int> parent = shape_parents(shape, n, rng);
      RandomLinkage c = test_cases::random_linkage(rng, parent);
      const BaseMotion bm = base_motion(c.base, Vec2(0, -980));
      ChainKinematics k;
      chain_kinematics(k, c.tree, c.base.angle, bm.velocity, c.q, c.qd);
      const bool with_extras = trial % 2 == 0;
      const std::vector<Force> fe = with_extras ? c.f_ext : std::vector<Force>{};
      const Eigen::VectorXd arm = with_extras ? c.armature : Eigen::VectorXd();
      Eigen::VectorXd aba, dense;
      articulated_body_forward_dynamics(aba, k, bm, c.qd, c.tau, fe, arm, ws);
      dense_forward_dynamics(dense, k, bm, c.qd, c.tau, fe, arm);
      EXPECT_LT(relative_error(aba, dense), 1e-9) << "shape " << shape << " trial " << trial << " n " << n;
      // And RNEA of the ABA's accelerations gives back the torques.
      if (!with_extras) {
        const Eigen::VectorXd tau = inverse_dynamics(k, bm, c.qd, aba, fe);
        EXPECT_LT(relative_error(tau, c.tau), 1e-9) << "shape " << shape << " trial " << trial;
      }
    }
  }
}

// The joint-space inertia of a tree is symmetric positive definite and
// M(i, j) = 0 exactly where neither joint is the other's ancestor: turning
// one branch's joint at zero velocity puts no torque on another branch.
TEST(TreeDynamics, BranchesDecoupleInJointSpaceInertia) {
  std::mt19937 rng(12);
  for (int shape = 0; shape < 4; ++shape) {
    const std::vector<int> parent = shape_parents(shape, 14, rng);
    RandomLinkage c = test_cases::random_linkage(rng, parent);
    ChainKinematics k;
    chain_kinematics(k, c.tree, 0.4, Motion::Zero(), c.q, c.qd);
    const Eigen::MatrixXd M = joint_space_inertia(k);
    EXPECT_LT((M - M.transpose()).norm(), 1e-9 * M.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    for (int i = 0; i < 14; ++i)
      for (int j = 0; j < 14; ++j)
        if (!is_ancestor(parent, i, j) && !is_ancestor(parent, j, i)) {
          EXPECT_EQ(M(i, j), 0.0) << i << "," << j;
        }
  }
}

// Single links hanging side by side from a still, unaccelerated base (a
// star of one-link strands) are independent pendulums: each one's
// acceleration is that of a one-link chain at its angle, rate and torque.
TEST(TreeDynamics, StarOfSingleLinksIsIndependentPendulums) {
  const std::vector<double> lengths{10, 25, 40, 17};
  LinkTree star;
  ASSERT_TRUE(make_cylinder_tree(star, lengths, {-1, -1, -1, -1}, 2.0, 1.0));
  Eigen::VectorXd q(4), qd(4), tau(4);
  q << -1.2, 0.3, -2.5, 1.9;
  qd << 0.5, -1.5, 2.0, 0.0;
  tau << 300, -1e4, 5e3, 0;
  const BaseMotion bm = base_motion(BaseState{}, Vec2(0, -980));
  ChainKinematics k;
  chain_kinematics(k, star, 0.0, bm.velocity, q, qd);
  AbaWorkspace ws;
  Eigen::VectorXd qdd;
  articulated_body_forward_dynamics(qdd, k, bm, qd, tau, {}, Eigen::VectorXd(), ws);
  for (int i = 0; i < 4; ++i) {
    // About the pivot: I = m h^2 / 3; gravity's torque m g (h / 2) cos(theta).
    const LinkInertia li = cylinder_link_inertia(lengths[size_t(i)], 2.0, 1.0);
    const double h = lengths[size_t(i)];
    const double expect = (tau(i) - li.mass * 980 * 0.5 * h * std::cos(q(i))) / (li.mass * h * h / 3);
    EXPECT_NEAR(qdd(i), expect, 1e-9 * std::abs(expect) + 1e-12) << "link " << i;
  }
}

// A serial chain through the tree path (make_cylinder_tree with parent[i]
// = i - 1, tree_from_joints) is the serial chain: the same links, the same
// angles, and the same accelerations as values the serial code gave before
// the tree (ffab658, its hex digits): bitwise, which HairInbetween's golden
// images depend on.
TEST(TreeDynamics, SerialChainThroughTreePathIsBitwiseSerial) {
  std::vector<double> L;
  std::vector<int> parent;
  for (int i = 0; i < 20; ++i) {
    L.push_back(6.0 + 0.5 * i);
    parent.push_back(i - 1);
  }
  LinkTree chain, tree;
  ASSERT_TRUE(make_cylinder_chain(chain, L, 2.0, 1.0));
  ASSERT_TRUE(make_cylinder_tree(tree, L, parent, 2.0, 1.0));
  EXPECT_TRUE(tree.is_serial());
  EXPECT_EQ(chain.parent, parent);
  Eigen::VectorXd q(20), qd(20), tau(20);
  for (int i = 0; i < 20; ++i) {
    q(i) = 0.1 * ((i * 7) % 5 - 2);
    qd(i) = 0.3 * ((i * 3) % 7 - 3);
    tau(i) = 100.0 * ((i * 5) % 9 - 4);
  }
  q(0) = -1.4;
  BaseState b;
  b.velocity = Vec2(30, -10);
  b.acceleration = Vec2(200, 50);
  b.angle = 0.2;
  b.angular_velocity = 0.5;
  const BaseMotion bm = base_motion(b, Vec2(0, -980));
  ChainKinematics k;
  chain_kinematics(k, tree, b.angle, bm.velocity, q, qd);
  AbaWorkspace ws;
  Eigen::VectorXd qdd;
  articulated_body_forward_dynamics(qdd, k, bm, qd, tau, {}, Eigen::VectorXd::Constant(20, 3.0), ws);
  EXPECT_EQ(qdd(0), -0x1.6116dec3b38d1p+7);
  EXPECT_EQ(qdd(7), -0x1.a5ef59fa7d58ep+6);
  EXPECT_EQ(qdd(13), 0x1.0a6720a4c793dp+5);
  EXPECT_EQ(qdd(19), -0x1.e64250a4b2e3fp+1);

  // Through the points: tree_from_joints with the serial parents is
  // chain_from_joints, bitwise.
  const std::vector<Vec2> pts = joint_positions(tree, b, q);
  LinkTree a, c;
  Eigen::VectorXd qa, qc;
  ASSERT_TRUE(chain_from_joints(a, qa, pts, b.angle, 2.0, 1.0));
  ASSERT_TRUE(tree_from_joints(c, qc, pts, parent, b.angle, 2.0, 1.0));
  EXPECT_EQ(a.length, c.length);
  EXPECT_EQ(a.parent, c.parent);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(qa(i), qc(i));

  // A simulation with springs, limits and gusty wind, 0.25 s: the serial
  // code's joint angles.
  SimulationParams p;
  p.wind.speed = 200;
  p.wind.gust_amplitude = 0.3;
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(20);
  rest(0) = -1.5;
  LinkageSimulator sim;
  ASSERT_TRUE(sim.reset(L, parent, rest, q, p));
  sim.advance_to(0.25);
  EXPECT_EQ(sim.q()(0), -0x1.373493278e79fp+0);
  EXPECT_EQ(sim.q()(7), -0x1.19b6f59570a07p-5);
  EXPECT_EQ(sim.q()(13), 0x1.974f63960e5e7p-6);
  EXPECT_EQ(sim.q()(19), 0x1.b048d1cada553p-5);
}

// Points: base first, then each link's end; a link starts at its parent's
// end. tree_from_joints inverts joint_positions, and names what is wrong.
TEST(Tree, FromJointsRoundTripsAndNamesBadArguments) {
  // A Y: trunk 0-1, branches 2 and 3 both from link 1's end (point 2).
  const std::vector<Vec2> pts{Vec2(0, 100), Vec2(2, 80), Vec2(3, 60), Vec2(-10, 45), Vec2(15, 44)};
  const std::vector<int> parent{-1, 0, 1, 1};
  LinkTree tree;
  Eigen::VectorXd q;
  ASSERT_TRUE(tree_from_joints(tree, q, pts, parent, 0.25, 2.0, 1.0));
  EXPECT_NEAR(tree.length[2], (pts[3] - pts[2]).norm(), 1e-12);
  EXPECT_NEAR(tree.length[3], (pts[4] - pts[2]).norm(), 1e-12);
  BaseState b;
  b.position = pts[0];
  b.angle = 0.25;
  const std::vector<Vec2> back = joint_positions(tree, b, q);
  ASSERT_EQ(back.size(), pts.size());
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_LT((back[i] - pts[i]).norm(), 1e-9) << i;
  // The branches' angles are relative to the trunk's last link.
  const double trunk = std::atan2(pts[2].y() - pts[1].y(), pts[2].x() - pts[1].x());
  EXPECT_NEAR(q(2), std::atan2(pts[3].y() - pts[2].y(), pts[3].x() - pts[2].x()) - trunk, 1e-12);

  const Status bad_parent = tree_from_joints(tree, q, pts, {-1, 0, 2, 1}, 0, 2, 1);
  EXPECT_FALSE(bad_parent);
  EXPECT_NE(bad_parent.message().find("parent"), std::string::npos) << bad_parent.message();
  const Status bad_size = tree_from_joints(tree, q, pts, {-1, 0, 1}, 0, 2, 1);
  EXPECT_FALSE(bad_size);
  EXPECT_NE(bad_size.message().find("parent"), std::string::npos) << bad_size.message();
  EXPECT_FALSE(tree_from_joints(tree, q, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 0)}, {-1, 0}, 0, 2, 1));
  EXPECT_FALSE(make_cylinder_tree(tree, {1, 2}, {0, -1}, 2, 1));
}

// The parts of eqs. 3-14, 3-15 along a tree: by depth along the longest
// path through the joint; a serial chain keeps chain_part(i, n).
TEST(Tree, JointPartsFollowDepth) {
  LinkTree y;
  // Trunk of 3 (0-2), branch of 6 (3-8) and branch of 3 (9-11) from 2.
  std::vector<int> parent{-1, 0, 1, 2, 3, 4, 5, 6, 7, 2, 9, 10};
  ASSERT_TRUE(make_cylinder_tree(y, std::vector<double>(12, 10.0), parent, 1, 1));
  std::vector<ChainPart> parts;
  tree_parts(parts, y);
  // Through the long branch the path is 9 links: thirds of 3 links; through
  // the short one 6 links: joint 9 is the 4th (3 * 3 / 6 = 1, middle), 10
  // and 11 the tip's.
  const ChainPart expect[12] = {ChainPart::Root,   ChainPart::Root,   ChainPart::Root,   ChainPart::Middle,
                                ChainPart::Middle, ChainPart::Middle, ChainPart::Tip,    ChainPart::Tip,
                                ChainPart::Tip,    ChainPart::Middle, ChainPart::Tip,    ChainPart::Tip};
  for (int i = 0; i < 12; ++i) EXPECT_EQ(parts[size_t(i)], expect[i]) << i;
  LinkTree chain;
  ASSERT_TRUE(make_cylinder_chain(chain, std::vector<double>(7, 5.0), 1, 1));
  tree_parts(parts, chain);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(parts[size_t(i)], chain_part(i, 7)) << i;
}
