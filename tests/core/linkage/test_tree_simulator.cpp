// SPDX-License-Identifier: Apache-2.0
// Time stepping of tree linkages (forked locks, Fig. 3-11): an undamped
// tree keeps its energy to O(h), and a Y-shaped lock on a base that moves
// sideways and stops follows it with its branches lagging the trunk, then
// settles back to rest; wind bends both branches downwind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/linkage/linkage.h"

using namespace celfx;
using namespace celfx::linkage;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDown = -kPi / 2;  // base angle 0: hanging straight down is q(0) = -pi/2

// The Y of these tests: a trunk of 4 links (0-3), branch A of 3 (4-6) and
// branch B of 3 (7-9), both leaving the trunk's end joint (point 4).
const std::vector<int> kYParent{-1, 0, 1, 2, 3, 4, 5, 3, 7, 8};
constexpr size_t kTrunkEnd = 4, kTipA = 7, kTipB = 10;  // points (chain.h)
}  // namespace

// The Y released bent (trunk 0.6 rad from the vertical, branches spread),
// no damping, no springs, still base, 2 s: the energy error stays under 1 %
// of the release's potential energy and falls with h (symplectic Euler,
// first order: a quarter of the step, under a third of the error).
TEST(TreeSimulator, EnergyKeptWithoutDamping) {
  auto worst_error = [](double h) {
    SimulationParams p;
    p.joints.ks = 0;
    p.joints.kd = 0;
    p.joints.limit_low = -100;
    p.joints.limit_high = 100;
    p.step = h;
    LinkageSimulator sim;
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(10);
    q0(0) = kDown + 0.6;
    q0(4) = 0.5;
    q0(7) = -0.4;
    EXPECT_TRUE(sim.reset(std::vector<double>(10, 15.0), kYParent, q0, q0, p));
    const double e0 = sim.energy();
    double mass = 0;
    for (double m : sim.chain().mass) mass += m;
    // The centre of mass is about 60 px below the base, raised by 1 - cos 0.6.
    const double scale = mass * 980 * 60 * (1 - std::cos(0.6));
    double worst = 0;
    while (sim.time() < 2.0) {
      sim.step();
      worst = std::max(worst, std::abs(sim.energy() - e0));
    }
    EXPECT_GT(sim.qd().norm(), 0.1);  // still swinging
    return worst / scale;
  };
  const double coarse = worst_error(1.0 / 1200), fine = worst_error(1.0 / 4800);
  EXPECT_LT(coarse, 1e-2);
  EXPECT_LT(fine, coarse / 3);
}

// The Y hangs under gravity from a base that, after 3 s still (the sag
// settles), moves 30 px to +x in 0.4 s (smoothstep) and stops. The
// measure of the lag: the time each point's lateral displacement first
// reaches half the base's travel (15 px). The trunk's end reaches it after
// the base, and each branch tip after the trunk's end, by more than 20
// steps (the motion reaches a branch through the trunk: Fig. 3-11's lock
// whips). 15 s later the lock is back at rest: the pose it sagged to
// before the move (the same joint angles, every point moved by 30 px), and
// still.
TEST(TreeSimulator, YLockBranchesLagTrunkAndSettle) {
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(10);
  rest(0) = kDown;
  rest(4) = 0.35;
  rest(7) = -0.35;
  SimulationParams p;
  p.joints.ks = 1500;
  p.joints.kd = 1000;
  p.joints.part_gain = {10.0, 3.0, 1.0};
  const double t0 = 3.0, T = 0.4, D = 30;
  LinkageSimulator sim;
  ASSERT_TRUE(sim.reset(std::vector<double>(10, 12.0), kYParent, rest, rest, p, [=](double t) {
    BaseState b;
    const double s = std::clamp((t - t0) / T, 0.0, 1.0);
    const bool moving = t > t0 && t < t0 + T;
    b.position = Vec2(D * s * s * (3 - 2 * s), 0);
    b.velocity = Vec2(moving ? D * 6 * s * (1 - s) / T : 0.0, 0);
    b.acceleration = Vec2(moving ? D * (6 - 12 * s) / (T * T) : 0.0, 0);
    return b;
  }));
  sim.advance_to(t0);
  ASSERT_LT(sim.qd().norm(), 1e-2);  // settled in its sag before the move
  const std::vector<Vec2> before = sim.joint_positions();
  const Eigen::VectorXd q_sag = sim.q();
  const size_t points[4] = {0, kTrunkEnd, kTipA, kTipB};
  double half[4] = {0, 0, 0, 0};
  while (sim.time() < t0 + 2.0) {
    sim.step();
    const std::vector<Vec2> j = sim.joint_positions();
    for (int m = 0; m < 4; ++m)
      if (half[m] == 0 && j[points[m]].x() - before[points[m]].x() >= D / 2) half[m] = sim.time();
  }
  for (int m = 0; m < 4; ++m) ASSERT_GT(half[m], 0.0) << "point " << points[m] << " never got half way";
  EXPECT_NEAR(half[0], t0 + T / 2, 2 * p.step);  // the base, by its smoothstep
  EXPECT_GT(half[1], half[0] + 20 * p.step) << "trunk end";
  EXPECT_GT(half[2], half[1] + 20 * p.step) << "branch A's tip";
  EXPECT_GT(half[3], half[1] + 20 * p.step) << "branch B's tip";

  sim.advance_to(t0 + 15.0);
  EXPECT_LT((sim.q() - q_sag).cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_LT(sim.qd().cwiseAbs().maxCoeff(), 1e-2);
  const std::vector<Vec2> after = sim.joint_positions();
  for (size_t i = 0; i < after.size(); ++i)
    EXPECT_LT((after[i] - before[i] - Vec2(D, 0)).norm(), 0.1) << "point " << i;
}

// Wind to +x (eq. 3-17) on the sprung Y: after 4 s every point of both
// branches and of the trunk lies downwind of where it hangs in still air,
// the tips most.
TEST(TreeSimulator, WindBendsBothBranchesDownwind) {
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(10);
  rest(0) = kDown;
  rest(4) = 0.35;
  rest(7) = -0.35;
  auto points_after = [&](double speed) {
    SimulationParams p;
    p.joints.ks = 30;
    p.joints.kd = 5;
    p.wind.speed = speed;
    p.wind.still_air = 5;
    LinkageSimulator sim;
    EXPECT_TRUE(sim.reset(std::vector<double>(10, 12.0), kYParent, rest, rest, p));
    sim.advance_to(4.0);
    return sim.joint_positions();
  };
  const std::vector<Vec2> still = points_after(0), windy = points_after(200);
  for (size_t i = 1; i < still.size(); ++i) EXPECT_GT(windy[i].x(), still[i].x()) << "point " << i;
  EXPECT_GT(windy[kTipA].x() - still[kTipA].x(), windy[kTrunkEnd].x() - still[kTrunkEnd].x());
  EXPECT_GT(windy[kTipB].x() - still[kTipB].x(), windy[kTrunkEnd].x() - still[kTrunkEnd].x());
}
