// SPDX-License-Identifier: Apache-2.0
// Feature frames (§3.2.34): the regression of eq. 3.22 by hand, the
// requested count with first and last kept and distinct frames over many
// inputs, a corner of the feature curve selected, and simulated motion.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/hair/feature_frames.h"
#include "core/hair/interval.h"

using namespace celfx;
using namespace celfx::hair;

// Residuals drawn from exp(-x^2 / sigma^2) give sigma back exactly; y = 0
// and y = 1 are left out (eq. 3.22's 0 < y < 1).
TEST(FeatureFrames, FitRecoversGaussianWidth) {
  std::vector<double> x, y;
  for (int i = 1; i <= 6; ++i) {
    x.push_back(i);
    y.push_back(std::exp(-double(i * i) / (2.5 * 2.5)));
  }
  x.push_back(7);
  y.push_back(0.0);
  x.push_back(8);
  y.push_back(1.0);
  EXPECT_NEAR(fit_gaussian_width(x, y), 2.5, 1e-12);
  EXPECT_EQ(fit_gaussian_width({1, 2}, {0.0, 1.0}), 0.0);
}

TEST(FeatureFrames, CountFirstLastDistinct) {
  std::mt19937 rng(13);
  std::normal_distribution<double> noise(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 10 + trial * 3;
    std::vector<Eigen::VectorXd> angles;
    double a = 0, b = 0;
    for (int i = 0; i < n; ++i) {
      a += 0.1 * noise(rng);
      b += (trial % 4 == 0) ? 0.0 : 0.05 * noise(rng);  // some curves are flat in b
      Eigen::VectorXd v(2);
      v << a, b;
      angles.push_back(v);
    }
    const std::vector<Eigen::VectorXd> f = motion_features(angles);
    for (int count : {2, 3, 5, n / 2, n}) {
      std::vector<int> sel;
      ASSERT_TRUE(select_feature_frames(sel, f, count));
      ASSERT_EQ(int(sel.size()), count) << "trial " << trial;
      EXPECT_EQ(sel.front(), 0);
      EXPECT_EQ(sel.back(), n - 1);
      for (size_t k = 1; k < sel.size(); ++k) EXPECT_LT(sel[k - 1], sel[k]);
    }
  }
  std::vector<int> sel;
  EXPECT_EQ(select_feature_frames(sel, std::vector<Eigen::VectorXd>(5, Eigen::VectorXd::Zero(1)), 6).code(),
            StatusCode::BadParam);
  EXPECT_EQ(select_feature_frames(sel, std::vector<Eigen::VectorXd>(5, Eigen::VectorXd::Zero(1)), 1).code(),
            StatusCode::BadParam);
}

// An angle that rises to frame 37 and falls back (a corner): keeping 3
// frames keeps the corner.
TEST(FeatureFrames, KeepsTheCorner) {
  std::vector<Eigen::VectorXd> angles;
  for (int i = 0; i < 60; ++i) angles.push_back(Eigen::VectorXd::Constant(1, i <= 37 ? i * 0.02 : (74 - i) * 0.02));
  std::vector<int> sel;
  ASSERT_TRUE(select_feature_frames(sel, motion_features(angles), 3));
  ASSERT_EQ(sel.size(), 3u);
  EXPECT_NEAR(sel[1], 37, 1);
}

// On a simulated interval (four times the frames asked), the selection
// returns the count asked, from the simulation's frames.
TEST(FeatureFrames, OnSimulatedMotion) {
  LockKeys keys;
  keys.key_a = {Vec2(0, 0), Vec2(0, -12), Vec2(0, -24), Vec2(0, -36), Vec2(0, -48)};
  keys.key_b = {Vec2(0, 0), Vec2(4, -11), Vec2(10, -22), Vec2(18, -32), Vec2(27, -41)};
  IntervalParams p;
  p.frames = 48;
  p.sim.wind.speed = 200;
  IntervalResult r;
  ASSERT_TRUE(simulate_interval(r, keys, p));
  std::vector<int> sel;
  ASSERT_TRUE(select_feature_frames(sel, motion_features(r.angles), 14));
  ASSERT_EQ(sel.size(), 14u);
  EXPECT_EQ(sel.front(), 0);
  EXPECT_EQ(sel.back(), 48);
  // The interval form: the same frames, and the poses of those frames.
  IntervalResult kept;
  std::vector<int> picked;
  ASSERT_TRUE(select_interval_frames(kept, picked, r, 14));
  EXPECT_EQ(picked, sel);
  ASSERT_EQ(kept.joints.size(), 14u);
  for (size_t k = 0; k < picked.size(); ++k) EXPECT_EQ(kept.joints[k], r.joints[size_t(picked[k])]);
  EXPECT_EQ(kept.joints.back(), r.joints.back());
}
