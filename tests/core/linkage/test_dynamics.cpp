// SPDX-License-Identifier: Apache-2.0
// Forward dynamics: the ABA against the dense solve (CRBA + RNEA + LDLT) on
// random chains, inverse dynamics undoing it, a moving base equal to the
// gravity it mimics, eq. 3-13's inertia, and the joint torques of eqs.
// 3-14 to 3-18.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "core/linkage/linkage.h"
#include "core/linkage/sincos.h"
#include "random_linkage.h"

using namespace celfx;
using namespace celfx::linkage;

namespace {

using test_cases::RandomLinkage;
using test_cases::relative_error;

RandomLinkage random_case(std::mt19937& rng, int n) { return test_cases::random_linkage(rng, test_cases::serial_parents(n)); }

}  // namespace

// ABA and the dense solve agree to 1e-9 (relative) on 200 random chains of
// 1 to 40 links, with moving bases, external forces and armature.
TEST(ForwardDynamics, AbaMatchesDenseSolve) {
  std::mt19937 rng(2024);
  AbaWorkspace ws;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 40;
    RandomLinkage c = random_case(rng, n);
    const Vec2 g(0, -980);
    const BaseMotion bm = base_motion(c.base, g);
    ChainKinematics k;
    chain_kinematics(k, c.tree, c.base.angle, bm.velocity, c.q, c.qd);
    const bool with_extras = trial % 2 == 0;
    const std::vector<Force> fe = with_extras ? c.f_ext : std::vector<Force>{};
    const Eigen::VectorXd arm = with_extras ? c.armature : Eigen::VectorXd();
    Eigen::VectorXd aba, dense;
    articulated_body_forward_dynamics(aba, k, bm, c.qd, c.tau, fe, arm, ws);
    dense_forward_dynamics(dense, k, bm, c.qd, c.tau, fe, arm);
    EXPECT_LT(relative_error(aba, dense), 1e-9) << "trial " << trial << " n " << n;
  }
}

// RNEA of the ABA's accelerations gives back the torques.
TEST(ForwardDynamics, InverseDynamicsUndoesAba) {
  std::mt19937 rng(5);
  AbaWorkspace ws;
  for (int trial = 0; trial < 50; ++trial) {
    RandomLinkage c = random_case(rng, 1 + trial % 25);
    const BaseMotion bm = base_motion(c.base, Vec2(0, -980));
    ChainKinematics k;
    chain_kinematics(k, c.tree, c.base.angle, bm.velocity, c.q, c.qd);
    Eigen::VectorXd qdd;
    articulated_body_forward_dynamics(qdd, k, bm, c.qd, c.tau, c.f_ext, Eigen::VectorXd(), ws);
    const Eigen::VectorXd tau = inverse_dynamics(k, bm, c.qd, qdd, c.f_ext);
    EXPECT_LT(relative_error(tau, c.tau), 1e-9) << "trial " << trial;
  }
}

// The joint-space inertia is symmetric positive definite; for one link it
// is the pivot inertia M h^2 / 3 of eq. 3-13's rod.
TEST(ForwardDynamics, JointSpaceInertia) {
  LinkTree one;
  ASSERT_TRUE(make_cylinder_chain(one, {30.0}, 2.0, 1.5));
  const LinkInertia li = cylinder_link_inertia(30.0, 2.0, 1.5);
  EXPECT_NEAR(li.mass, 1.5 * 3.14159265358979323846 * 4.0 * 30.0, 1e-9);
  EXPECT_NEAR(li.inertia, li.mass * 900.0 / 12.0, 1e-9);
  ChainKinematics k;
  chain_kinematics(k, one, 0.7, Motion::Zero(), Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(joint_space_inertia(k)(0, 0), li.mass * 900.0 / 3.0, 1e-6);
  std::mt19937 rng(9);
  RandomLinkage c = random_case(rng, 12);
  chain_kinematics(k, c.tree, 0.0, Motion::Zero(), c.q, c.qd);
  const Eigen::MatrixXd M = joint_space_inertia(k);
  EXPECT_LT((M - M.transpose()).norm(), 1e-9 * M.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
}

// A base accelerating up by a (no rotation) is gravity g - a on a still
// base: the same accelerations.
TEST(ForwardDynamics, MovingBaseActsLikeGravity) {
  std::mt19937 rng(3);
  RandomLinkage c = random_case(rng, 8);
  AbaWorkspace ws;
  BaseState moving;
  moving.acceleration = Vec2(120, 500);
  BaseState still;
  ChainKinematics km, ks;
  const BaseMotion bm = base_motion(moving, Vec2(0, -980));
  const BaseMotion bs = base_motion(still, Vec2(-120, -1480));
  chain_kinematics(km, c.tree, 0.0, bm.velocity, c.q, c.qd);
  chain_kinematics(ks, c.tree, 0.0, bs.velocity, c.q, c.qd);
  Eigen::VectorXd a, b;
  articulated_body_forward_dynamics(a, km, bm, c.qd, c.tau, {}, Eigen::VectorXd(), ws);
  articulated_body_forward_dynamics(b, ks, bs, c.qd, c.tau, {}, Eigen::VectorXd(), ws);
  EXPECT_LT(relative_error(a, b), 1e-12);
}

// Eqs. 3-14, 3-15: K = K_part K h^3 per part; eq. 3-18: the limit spring
// acts only outside the range and pulls back to the limit crossed.
TEST(JointTorques, SpringsScaleWithLengthCubedAndPart) {
  LinkTree chain;
  ASSERT_TRUE(make_cylinder_chain(chain, {10, 10, 10, 20, 20, 20}, 1.0, 1.0));
  JointParams p;
  p.ks = 3;
  p.kd = 0.5;
  p.part_gain = {4.0, 2.0, 1.0};
  const Eigen::VectorXd rest = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6);
  JointSprings s;
  s.reset(6);
  add_joint_springs(s, chain, p, rest);
  const double expect_k[6] = {4 * 3 * 1e3, 4 * 3 * 1e3, 2 * 3 * 1e3, 2 * 3 * 8e3, 3 * 8e3, 3 * 8e3};
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(s.k(i), expect_k[i]) << i;
    EXPECT_DOUBLE_EQ(s.d(i), expect_k[i] / 3 * 0.5) << i;
  }
  EXPECT_EQ(chain_part(0, 6), ChainPart::Root);
  EXPECT_EQ(chain_part(2, 6), ChainPart::Middle);
  EXPECT_EQ(chain_part(5, 6), ChainPart::Tip);
  // At rest and still, no torque (eq. 3-16).
  EXPECT_LT(s.torque(rest, Eigen::VectorXd::Zero(6)).norm(), 1e-9);

  JointSprings lim;
  lim.reset(6);
  Eigen::VectorXd q = rest;
  q(1) += p.limit_high + 0.2;
  q(4) += p.limit_low - 0.1;
  add_soft_limits(lim, chain, p, rest, q);
  const Eigen::VectorXd t = lim.torque(q, Eigen::VectorXd::Zero(6));
  EXPECT_NEAR(t(1), -p.limit_ks * 1e3 * 0.2, 1e-6);
  EXPECT_NEAR(t(4), p.limit_ks * 8e3 * 0.1, 1e-6);
  for (int i : {0, 2, 3, 5}) EXPECT_EQ(t(i), 0.0);
}

TEST(Chain, FromJointsRoundTrips) {
  const std::vector<Vec2> joints{Vec2(10, 50), Vec2(20, 40), Vec2(25, 20), Vec2(24, 0)};
  LinkTree chain;
  Eigen::VectorXd q;
  ASSERT_TRUE(chain_from_joints(chain, q, joints, 0.3, 2.0, 1.0));
  BaseState b;
  b.position = joints[0];
  b.angle = 0.3;
  const std::vector<Vec2> p = joint_positions(chain, b, q);
  ASSERT_EQ(p.size(), joints.size());
  for (size_t i = 0; i < p.size(); ++i) EXPECT_LT((p[i] - joints[i]).norm(), 1e-9);
  EXPECT_FALSE(chain_from_joints(chain, q, {Vec2(1, 1), Vec2(1, 1)}, 0, 2, 1));
}

// Our sincos against libm over a wide range of angles.
TEST(SinCos, MatchesLibm) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = i < 1000 ? (i - 500) * 3.14159265358979323846 / 8 : u(rng);
    const SinCos sc = sincos_of(x);
    ASSERT_NEAR(sc.s, std::sin(x), 1e-15) << x;
    ASSERT_NEAR(sc.c, std::cos(x), 1e-15) << x;
  }
}
