// SPDX-License-Identifier: Apache-2.0
// Time stepping: the pendulum's small-angle period, energy kept without
// damping, a damped chain hanging straight, wind bending it downwind, stiff
// springs staying stable, impulses, gusts, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "core/linkage/linkage.h"

using namespace celfx;
using namespace celfx::linkage;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDown = -kPi / 2;  // base angle 0: a hanging chain has q(0) = -pi/2

SimulationParams free_params() {
  SimulationParams p;
  p.joints.ks = 0;
  p.joints.kd = 0;
  p.joints.limit_low = -100;
  p.joints.limit_high = 100;
  return p;
}

Eigen::VectorXd hanging(int n) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  q(0) = kDown;
  return q;
}
}  // namespace

// One link of length L from a fixed pivot: T = 2 pi sqrt(2 L / (3 g)).
TEST(Simulator, PendulumSmallAnglePeriod) {
  const double L = 100, g = 980;
  SimulationParams p = free_params();
  LinkageSimulator sim;
  Eigen::VectorXd q0 = Eigen::VectorXd::Constant(1, kDown + 0.02);
  ASSERT_TRUE(sim.reset({L}, q0, q0, p));
  const double expected = 2 * kPi * std::sqrt(2 * L / (3 * g));
  // Upward zero crossings of q - down, interpolated within the step.
  std::vector<double> crossings;
  double prev = sim.q()(0) - kDown;
  while (sim.time() < 5 * expected && crossings.size() < 5) {
    sim.step();
    const double cur = sim.q()(0) - kDown;
    if (prev < 0 && cur >= 0) crossings.push_back(sim.time() - p.step * cur / (cur - prev));
    prev = cur;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  EXPECT_NEAR(period / expected, 1.0, 2e-3);
}

// Five links released straight at 0.6 rad from the vertical, no damping,
// no springs, for 2 s: the energy error stays under 1 % of the potential
// energy of the release, and is first order in h (symplectic Euler: it
// oscillates, it does not drift).
TEST(Simulator, EnergyKeptWithoutDamping) {
  auto worst_error = [](double h) {
    SimulationParams p = free_params();
    p.step = h;
    LinkageSimulator sim;
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(5);
    q0(0) = kDown + 0.6;
    EXPECT_TRUE(sim.reset({20, 20, 20, 20, 20}, q0, q0, p));
    const double e0 = sim.energy();
    double mass = 0;
    for (double m : sim.chain().mass) mass += m;
    const double scale = mass * 980 * 50 * (1 - std::cos(0.6));  // the centre of mass is 50 px out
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

// A damped chain without springs, released bent, ends up hanging straight
// down, at rest. (The root carries the whole chain: with damping scaled by
// h^3 alone it settles slowly, which is what K_part is for.)
TEST(Simulator, DampedChainHangsStraight) {
  SimulationParams p = free_params();
  p.joints.kd = 200;
  p.joints.part_gain = {30.0, 3.0, 1.0};
  LinkageSimulator sim;
  Eigen::VectorXd q0(6);
  q0 << 0.3, 0.5, -0.4, 0.8, -0.2, 0.6;
  ASSERT_TRUE(sim.reset({15, 15, 15, 15, 15, 15}, q0, q0, p));
  sim.advance_to(20.0);
  const Eigen::VectorXd expect = hanging(6);
  for (int i = 0; i < 6; ++i) {
    // Free joints may have turned whole revolutions on the way.
    const double turns = std::round((sim.q()(i) - expect(i)) / (2 * kPi));
    EXPECT_NEAR(sim.q()(i) - 2 * kPi * turns, expect(i), 2e-3) << "joint " << i;
    EXPECT_NEAR(sim.qd()(i), 0.0, 1e-2) << "joint " << i;
  }
  // Started at rest hanging straight, it stays exactly so.
  LinkageSimulator still;
  ASSERT_TRUE(still.reset({15, 15, 15}, hanging(3), hanging(3), p));
  still.advance_to(1.0);
  EXPECT_LT((still.q() - hanging(3)).norm(), 1e-12);
}

// Wind to +x on a chain sprung to hang down: every joint moves downwind of
// the root, and more so with more wind; the wind force is eq. 3-17 at rest.
TEST(Simulator, WindBendsDownwind) {
  SimulationParams p;
  p.joints.ks = 30;
  p.joints.kd = 1;
  auto tip_x = [&](double speed) {
    SimulationParams q = p;
    q.wind.speed = speed;
    LinkageSimulator sim;
    EXPECT_TRUE(sim.reset({12, 12, 12, 12, 12}, hanging(5), hanging(5), q));
    sim.advance_to(4.0);
    const std::vector<Vec2> j = sim.joint_positions();
    for (size_t i = 1; i < j.size(); ++i) EXPECT_GT(j[i].x(), j[i - 1].x() - 1e-9) << "speed " << speed;
    return j.back().x();
  };
  const double none = tip_x(0), some = tip_x(150), more = tip_x(300);
  EXPECT_NEAR(none, 0.0, 1e-9);
  EXPECT_GT(some, 5.0);
  EXPECT_GT(more, some + 5.0);

  // Eq. 3-17 on a still vertical link: rho W L V^2 sin(90 deg), along +x.
  LinkTree chain;
  ASSERT_TRUE(make_cylinder_chain(chain, {10.0}, 2.0, 1.0));
  ChainKinematics k;
  chain_kinematics(k, chain, 0, Motion::Zero(), Eigen::VectorXd::Constant(1, kDown), Eigen::VectorXd::Zero(1));
  std::vector<Force> f(1, Force::Zero());
  WindParams w;
  w.speed = 100;
  add_wind_forces(f, chain, k, w, 0.0);
  EXPECT_NEAR(f[0](1), w.air_density * w.width * 10.0 * 1e4, 1e-9);
  EXPECT_NEAR(f[0](2), 0.0, 1e-9);
}

// Springs far too stiff for an explicit step at h (omega h >> 2): the
// implicit joints stay bounded and settle at the rest pose.
TEST(Simulator, StiffSpringsStayStable) {
  SimulationParams p;
  p.joints.ks = 1e9;
  p.joints.kd = 0;
  p.gravity = Vec2(0, 0);
  LinkageSimulator sim;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(4);
  Eigen::VectorXd q0(4);
  q0 << 0.5, -0.5, 0.5, -0.5;
  ASSERT_TRUE(sim.reset({10, 10, 10, 10}, rest, q0, p));
  double e_prev = sim.energy();
  for (int s = 0; s < 1200; ++s) {
    sim.step();
    ASSERT_TRUE(sim.q().allFinite());
    ASSERT_LT(sim.q().cwiseAbs().maxCoeff(), 1.0);
  }
  EXPECT_LT(sim.q().norm(), 0.05);
  EXPECT_LT(sim.energy(), e_prev + 1e-6);
}

// An impulse J at the centre of a free link on a pivot: at the step it
// lands, the angular rate jumps by (r x J) / I_pivot; nothing before it.
TEST(Simulator, ImpulseAtLinkAndTime) {
  SimulationParams p = free_params();
  p.gravity = Vec2(0, 0);
  LinkageSimulator sim;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(1);
  ASSERT_TRUE(sim.reset({40.0}, q0, q0, p));
  Impulse im;
  im.link = 0;
  im.time = 0.1;
  im.impulse = Vec2(0, 5000);
  ASSERT_TRUE(sim.add_impulse(im));
  EXPECT_FALSE(sim.add_impulse(Impulse{3, 0.0, Vec2(1, 0), 0.5}));
  sim.advance_to(0.1);
  EXPECT_EQ(sim.qd()(0), 0.0);
  sim.step();
  const double I = sim.chain().mass[0] * 1600.0 / 3.0;
  EXPECT_NEAR(sim.qd()(0), 20.0 * 5000 / I, 1e-9);
}

// Gusts: in [-1, 1], smooth, reproducible from the seed.
TEST(Simulator, GustsAreSeeded) {
  WindParams a, b;
  a.gust_seed = 1;
  b.gust_seed = 2;
  double diff = 0;
  for (int i = 0; i < 500; ++i) {
    const double t = i * 0.01;
    const double ga = gust_noise(a, t);
    EXPECT_GE(ga, -1.0);
    EXPECT_LE(ga, 1.0);
    EXPECT_EQ(ga, gust_noise(a, t));
    diff += std::abs(ga - gust_noise(b, t));
    EXPECT_LT(std::abs(gust_noise(a, t + 1e-4) - ga), 1e-2);
  }
  EXPECT_GT(diff, 10.0);
}

// The same inputs give bitwise the same states, with wind, gusts, a moving
// base and an impulse.
TEST(Simulator, Deterministic) {
  auto run = [] {
    SimulationParams p;
    p.wind.speed = 200;
    p.wind.gust_amplitude = 0.5;
    p.wind.direction = 0.3;
    LinkageSimulator sim;
    EXPECT_TRUE(sim.reset({10, 11, 12, 13}, hanging(4), hanging(4), p, [](double t) {
      BaseState b;
      b.position = Vec2(50 * std::sin(3 * t), 0);
      b.velocity = Vec2(150 * std::cos(3 * t), 0);
      b.acceleration = Vec2(-450 * std::sin(3 * t), 0);
      return b;
    }));
    EXPECT_TRUE(sim.add_impulse(Impulse{2, 0.25, Vec2(300, 0), 0.5}));
    sim.advance_to(1.0);
    return sim.q();
  };
  const Eigen::VectorXd a = run(), b = run();
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a(i), b(i));
}

// A base swinging sideways drags the chain along and sets it swinging.
TEST(Simulator, MovingBaseDragsChain) {
  SimulationParams p;
  LinkageSimulator sim;
  ASSERT_TRUE(sim.reset({10, 10, 10}, hanging(3), hanging(3), p, [](double t) {
    BaseState b;
    b.position = Vec2(100 * t * t, 0);
    b.velocity = Vec2(200 * t, 0);
    b.acceleration = Vec2(200, 0);
    return b;
  }));
  sim.advance_to(0.5);
  const std::vector<Vec2> j = sim.joint_positions();
  EXPECT_NEAR(j[0].x(), 25.0, 1e-9);
  // Accelerating to +x, the chain trails behind (-x of the root).
  EXPECT_LT(j.back().x(), j[0].x() - 1.0);
}
