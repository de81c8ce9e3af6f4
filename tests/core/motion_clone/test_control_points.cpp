// SPDX-License-Identifier: Apache-2.0
// Control points (§3.1.32): the natural cubic spline; choosing control
// joints by count or explicitly (root and tip always in); a lock with fewer
// joints than control points is an error; every joint kept changes
// nothing; where they sit sets the stiffness as Fig. 3-6 says.
#include <gtest/gtest.h>

#include <cmath>

#include "core/motion_clone/motion_clone.h"
#include "reference_sim.h"

using namespace celfx;
using namespace celfx::motion_clone;

TEST(ControlPoints, NaturalCubicSpline) {
  const std::vector<double> x{0, 0.2, 0.5, 0.6, 1.0};
  // A straight line comes back exactly, inside and (extended) outside.
  std::vector<double> y;
  for (double v : x) y.push_back(3 - 2 * v);
  const std::vector<double> at{-0.1, 0, 0.1, 0.35, 0.6, 0.9, 1.0, 1.2};
  const std::vector<double> v = natural_cubic_spline(x, y, at);
  for (size_t i = 0; i < at.size(); ++i) EXPECT_NEAR(v[i], 3 - 2 * at[i], 1e-12) << at[i];
  // Through the knots of any data; two knots: the line.
  const std::vector<double> z{1, -2, 0.5, 4, 0};
  const std::vector<double> k = natural_cubic_spline(x, z, x);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(k[i], z[i], 1e-12);
  EXPECT_NEAR(natural_cubic_spline({0, 1}, {2, 4}, {0.25})[0], 2.5, 1e-15);
  // Natural spline through (0,0) (1,1) (2,0): M1 = -3, value at 0.5 is
  // 0.5 + (0.125 - 0.5) * (-3) / 6 = 0.6875.
  EXPECT_NEAR(natural_cubic_spline({0, 1, 2}, {0, 1, 0}, {0.5})[0], 0.6875, 1e-12);
}

TEST(ControlPoints, ByCountAndExplicit) {
  std::vector<int> c;
  ASSERT_TRUE(control_joints_by_count(c, 10, 4));
  EXPECT_EQ(c, (std::vector<int>{0, 3, 6, 9}));
  ASSERT_TRUE(control_joints_by_count(c, 10, 2));
  EXPECT_EQ(c, (std::vector<int>{0, 9}));
  ASSERT_TRUE(control_joints_by_count(c, 5, 5));
  EXPECT_EQ(c, (std::vector<int>{0, 1, 2, 3, 4}));
  ASSERT_TRUE(control_joints_explicit(c, 10, {5, 2, 5}));
  EXPECT_EQ(c, (std::vector<int>{0, 2, 5, 9}));
  ASSERT_TRUE(control_joints_explicit(c, 10, {}));
  EXPECT_EQ(c, (std::vector<int>{0, 9}));
  EXPECT_FALSE(control_joints_by_count(c, 10, 1));
}

// The bad input: a reference lock with fewer joints than control
// points, by count and explicitly.
TEST(ControlPoints, FewerJointsThanControlPointsIsAnError) {
  std::vector<int> c;
  const Status s = control_joints_by_count(c, 3, 5);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("has 3 joints, fewer than the 5 control points"), std::string::npos) << s.message();
  const Status e = control_joints_explicit(c, 4, {1, 6});
  ASSERT_FALSE(e);
  EXPECT_NE(e.message().find("joint 6 is not on the reference lock, which has 4 joints"), std::string::npos)
      << e.message();
  TorqueTrack t;
  t.fraction = {0, 0.5};
  t.torque.assign(3, Eigen::VectorXd::Zero(2));
  EXPECT_FALSE(apply_control_points(t, {0, 1, 2}));
  EXPECT_FALSE(apply_control_points(t, {0}));
}

// Every joint a control point: the torques are unchanged; two (root, tip):
// the torques lie on the straight line between theirs.
TEST(ControlPoints, AllJointsKeepTheTrack) {
  const test::SimulatedReference r = test::simulate_reference(8, 12, 24, 250);
  TorqueTrack t;
  ASSERT_TRUE(measure_torques(t, test::measure(r), r.fps));
  TorqueTrack all = t, two = t;
  std::vector<int> c;
  ASSERT_TRUE(control_joints_by_count(c, 8, 8));
  ASSERT_TRUE(apply_control_points(all, c));
  for (int f = 0; f < t.frames(); ++f) EXPECT_LT((all.torque[size_t(f)] - t.torque[size_t(f)]).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(all.control_joints, c);
  ASSERT_TRUE(apply_control_points(two, {0, 7}));
  for (int f = 0; f < t.frames(); ++f)
    for (int j = 0; j < 8; ++j) {
      const double w = t.fraction[size_t(j)] / t.fraction[7];
      EXPECT_NEAR(two.torque[size_t(f)](j), (1 - w) * t.torque[size_t(f)](0) + w * t.torque[size_t(f)](7), 1e-9);
    }
}

// Fig. 3-6 on a 12-link lock blown by a gusty wind: control points dense
// near the root (a: 0, 1, 2, 3, 11) give a harder motion than the original
// (every joint), and dense near the tip (b: 0, 8, 9, 10, 11) a softer one
// than (a). Hardness is measured as the lock's bending: the rms over
// frames and joints of the change of the relative joint angles (theta_j -
// theta_{j-1}) from their rest values.
TEST(ControlPoints, PlacementSetsStiffnessAsFig3_6) {
  const test::SimulatedReference r = test::simulate_reference(12, 10, 72, 250);
  TorqueTrack t;
  ASSERT_TRUE(measure_torques(t, test::measure(r), r.fps));
  const CloneTarget target{std::vector<double>(12, 10.0), Eigen::Map<const Eigen::VectorXd>(t.rest_angle.data(), 12)};
  auto measures = [&](const std::vector<int>& control, double& bend, double& amp, double& tip) {
    TorqueTrack c = t;
    if (!control.empty()) {
      ASSERT_TRUE(apply_control_points(c, control));
    }
    CloneParams p;
    p.restoring = 10;
    ClonedMotion m;
    ASSERT_TRUE(clone_motion(m, c, target, p));
    double b = 0, a = 0, tp = 0;
    int nb = 0, na = 0;
    for (const Eigen::VectorXd& q : m.angles) {
      const Eigen::VectorXd d = q - target.rest_angle;
      for (int j = 1; j < 12; ++j) b += std::pow(d(j) - d(j - 1), 2), ++nb;
      for (int j = 0; j < 12; ++j) a += d(j) * d(j), ++na;
      tp += d(11) * d(11);
    }
    bend = std::sqrt(b / nb);
    amp = std::sqrt(a / na);
    tip = std::sqrt(tp / double(m.angles.size()));
  };
  double b0, a0, t0, ba, aa, ta, bb, ab, tb;
  measures({}, b0, a0, t0);
  measures({0, 1, 2, 3, 11}, ba, aa, ta);
  measures({0, 8, 9, 10, 11}, bb, ab, tb);
  std::printf("Fig 3-6: bend all %.4f  root-dense %.4f  tip-dense %.4f\n", b0, ba, bb);
  std::printf("Fig 3-6: amp  all %.4f  root-dense %.4f  tip-dense %.4f\n", a0, aa, ab);
  std::printf("Fig 3-6: tip  all %.4f  root-dense %.4f  tip-dense %.4f\n", t0, ta, tb);
  // (a) harder than the original: at least 10 % less bending (measured
  // 0.0291 vs 0.0345 rad); (b) softer than (a): at least 10 % more bending
  // (measured 0.0341), about the original's.
  EXPECT_LT(ba, 0.9 * b0);
  EXPECT_GT(bb, 1.1 * ba);
  EXPECT_LE(bb, b0 * 1.05);
  // The tip's own torque is always kept, so its angle is the original's
  // (absolute angles: each segment turns about its own fulcrum, §3.1.22).
  EXPECT_NEAR(ta, t0, 1e-9);
  EXPECT_NEAR(tb, t0, 1e-9);
  (void)a0, (void)aa, (void)ab;
}
