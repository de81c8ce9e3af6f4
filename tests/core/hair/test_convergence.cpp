// SPDX-License-Identifier: Apache-2.0
// The convergence torque (eq. 3-19) and the interval simulation: the gain
// schedule, the outboard inertia, the last frame equal to key B, joints
// held once arrived, lengths interpolated, continuity, wind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/hair/hair.h"

using namespace celfx;
using namespace celfx::hair;

namespace {

// A lock hanging from (100, 200): joints every `len` px at the given
// absolute angles from straight down (positive: towards +x).
std::vector<Vec2> lock(const std::vector<double>& bend, double len, Vec2 root = Vec2(100, 200)) {
  std::vector<Vec2> j{root};
  for (double a : bend) j.push_back(j.back() + len * Vec2(std::sin(a), -std::cos(a)));
  return j;
}

double max_step(const IntervalResult& r) {
  double worst = 0;
  for (size_t f = 1; f < r.joints.size(); ++f)
    for (size_t j = 0; j < r.joints[f].size(); ++j) worst = std::max(worst, (r.joints[f][j] - r.joints[f - 1][j]).norm());
  return worst;
}

}  // namespace

TEST(Convergence, GainRisesFromZeroToOne) {
  ConvergenceParams p;
  EXPECT_EQ(convergence_gain_fraction(p, 0.0), 0.0);
  EXPECT_EQ(convergence_gain_fraction(p, 1.0), 1.0);
  EXPECT_EQ(convergence_gain_fraction(p, 2.0), 1.0);
  double prev = 0;
  for (int i = 1; i <= 100; ++i) {
    const double g = convergence_gain_fraction(p, i / 100.0);
    EXPECT_GT(g, prev);
    prev = g;
  }
  EXPECT_NEAR(convergence_gain_fraction(p, 0.5), 0.25, 1e-15);  // s^2
}

// The suffix-sum inertia equals the direct sum over the outboard links.
TEST(Convergence, OutboardInertiaMatchesDirectSum) {
  linkage::LinkTree c;
  ASSERT_TRUE(linkage::make_cylinder_chain(c, {5, 9, 13, 4, 7}, 1.5, 2.0));
  const Eigen::VectorXd I = outboard_inertia(c);
  for (int i = 0; i < c.size(); ++i) {
    double direct = 0, along = 0;
    for (int j = i; j < c.size(); ++j) {
      const double d = along + 0.5 * c.length[size_t(j)];
      direct += c.inertia[size_t(j)] + c.mass[size_t(j)] * d * d;
      along += c.length[size_t(j)];
    }
    EXPECT_NEAR(I(i), direct, 1e-9 * direct);
  }
}

// On a tree (a forked lock, Fig. 3-11) the outboard inertia of a joint is
// over its subtree, each path laid straight from the joint: the direct sum
// with the distance along the path to each link's centre.
TEST(Convergence, OutboardInertiaOfTreeIsOverSubtree) {
  // Trunk 0-1, branch 2-3 from the trunk's end, branch 4 from link 0's end.
  const std::vector<int> parent{-1, 0, 1, 2, 0};
  linkage::LinkTree c;
  ASSERT_TRUE(linkage::make_cylinder_tree(c, {5, 9, 13, 4, 7}, parent, 1.5, 2.0));
  const Eigen::VectorXd I = outboard_inertia(c);
  // Path length from the base to each link's joint, by walking up.
  auto at = [&](int j) {
    double L = 0;
    for (int a = parent[size_t(j)]; a >= 0; a = parent[size_t(a)]) L += c.length[size_t(a)];
    return L;
  };
  for (int i = 0; i < c.size(); ++i) {
    double direct = 0;
    for (int j = 0; j < c.size(); ++j) {
      bool below = false;
      for (int a = j; a >= 0; a = parent[size_t(a)]) below = below || a == i;
      if (!below) continue;
      const double d = at(j) - at(i) + 0.5 * c.length[size_t(j)];
      direct += c.inertia[size_t(j)] + c.mass[size_t(j)] * d * d;
    }
    EXPECT_NEAR(I(i), direct, 1e-9 * direct) << i;
  }
}

// The holding torque of a still tree in gravity is minus gravity's moment
// about each joint of the links beyond it (its subtree), each link's weight
// at its centre, from the points alone.
TEST(Convergence, HoldingTorqueOfTreeBalancesSubtreeWeight) {
  const std::vector<int> parent{-1, 0, 1, 1, 3, 0};
  const std::vector<Vec2> pts{Vec2(0, 0),   Vec2(2, -10),  Vec2(4, -22), Vec2(-6, -30),
                              Vec2(9, -31), Vec2(14, -40), Vec2(-5, -18)};
  linkage::LinkTree c;
  Eigen::VectorXd q;
  ASSERT_TRUE(linkage::tree_from_joints(c, q, pts, parent, 0.0, 2.0, 1.0));
  const Vec2 g(0, -980);
  const Eigen::VectorXd tau = holding_torque(c, q, g, linkage::WindParams{}, 0.0);
  for (int i = 0; i < c.size(); ++i) {
    const Vec2 joint = pts[size_t(parent[size_t(i)] + 1)];
    double moment = 0;
    for (int j = 0; j < c.size(); ++j) {
      bool below = false;
      for (int a = j; a >= 0; a = parent[size_t(a)]) below = below || a == i;
      if (!below) continue;
      const Vec2 centre = 0.5 * (pts[size_t(parent[size_t(j)] + 1)] + pts[size_t(j) + 1]);
      moment += linkage::cross2(centre - joint, c.mass[size_t(j)] * g);
    }
    EXPECT_NEAR(tau(i), -moment, 1e-9 * std::abs(moment) + 1e-9) << i;
  }
}

// Key A hangs straight, key B is bent to the side, with other link lengths
// and a root moved by (20, 5): frame 0 is A, the last frame B (1e-6 px),
// every joint arrived on its own before the end (no snap needed), and no
// frame jumps far. Likewise for intervals of 4 to 96 frames, with and
// without wind.
TEST(Interval, LastFrameIsKeyB) {
  LockKeys keys;
  keys.key_a = lock({0, 0, 0, 0, 0, 0}, 15);
  keys.key_b = lock({0.3, 0.5, 0.7, 0.9, 1.0, 1.1}, 16, Vec2(120, 205));
  IntervalParams p;
  p.frames = 12;
  IntervalResult r;
  ASSERT_TRUE(simulate_interval(r, keys, p));
  ASSERT_EQ(r.joints.size(), 13u);
  for (size_t j = 0; j < keys.key_a.size(); ++j) {
    EXPECT_LT((r.joints.front()[j] - keys.key_a[j]).norm(), 1e-9);
    EXPECT_LT((r.joints.back()[j] - keys.key_b[j]).norm(), 1e-6);
  }
  EXPECT_LT(r.final_position_error, 1e-6);
  for (double s : r.arrival) {
    EXPECT_GE(s, p.convergence.arrive_after);
    EXPECT_LT(s, 1.0);
  }
  EXPECT_EQ(r.final_angle_error, 0.0);
  // The tip travels ~88 px over 12 frames; no frame moves a joint more
  // than 40 % of that (the snap of a late joint would show here).
  EXPECT_LT(max_step(r), 0.4 * (keys.key_b.back() - keys.key_a.back()).norm());
  // The motion is not a straight blend: the frames in between differ from
  // key A and key B.
  EXPECT_GT((r.joints[6].back() - keys.key_a.back()).norm(), 5.0);
  EXPECT_GT((r.joints[6].back() - keys.key_b.back()).norm(), 5.0);

  for (int frames : {4, 24, 96}) {
    for (double wind : {0.0, 250.0}) {
      IntervalParams q;
      q.frames = frames;
      q.sim.wind.speed = wind;
      q.sim.wind.gust_amplitude = 0.4;
      IntervalResult rq;
      ASSERT_TRUE(simulate_interval(rq, keys, q));
      EXPECT_LT(rq.final_position_error, 1e-6);
      EXPECT_EQ(rq.final_angle_error, 0.0) << frames << " frames, wind " << wind;
    }
  }
}

// A joint that arrives is held: from its arrival on, its angle is the
// target's in every frame.
TEST(Interval, ArrivedJointsAreHeld) {
  LockKeys keys;
  keys.key_a = lock({0, 0.1, 0.2, 0.3}, 12);
  keys.key_b = lock({-0.4, -0.3, -0.1, 0.2}, 12);
  IntervalParams p;
  p.frames = 24;
  IntervalResult r;
  ASSERT_TRUE(simulate_interval(r, keys, p));
  const Eigen::VectorXd& last = r.angles.back();
  for (size_t j = 0; j < r.arrival.size(); ++j) {
    for (int f = 0; f <= p.frames; ++f) {
      // Frame f samples step round(f N / frames): after the arrival fraction
      // (plus a step) the relative angle is frozen.
      if (double(f) / p.frames <= r.arrival[j] + 1e-3) continue;
      const double rel = r.angles[size_t(f)](Eigen::Index(j)) - (j ? r.angles[size_t(f)](Eigen::Index(j - 1)) : 0.0);
      const double rel_last = last(Eigen::Index(j)) - (j ? last(Eigen::Index(j - 1)) : 0.0);
      EXPECT_NEAR(rel, rel_last, 1e-12) << "joint " << j << " frame " << f;
    }
  }
}

// With wind, gusts and an impulse the lock still ends on key B; the wind
// pushes the middle frames downwind of the windless ones.
TEST(Interval, WindStillConverges) {
  LockKeys keys;
  keys.key_a = lock({0.1, 0.1, 0.1, 0.1, 0.1}, 14);
  keys.key_b = lock({0.2, 0.25, 0.3, 0.35, 0.4}, 14);
  IntervalParams calm;
  calm.frames = 16;
  IntervalParams windy = calm;
  windy.sim.wind.speed = 250;
  windy.sim.wind.gust_amplitude = 0.4;
  windy.impulses.push_back(linkage::Impulse{3, 0.1, Vec2(2e4, 0), 0.5});
  IntervalResult a, b;
  ASSERT_TRUE(simulate_interval(a, keys, calm));
  ASSERT_TRUE(simulate_interval(b, keys, windy));
  EXPECT_LT(b.final_position_error, 1e-6);
  EXPECT_LT(b.final_angle_error, 0.05);
  EXPECT_GT(b.joints[6].back().x(), a.joints[6].back().x() + 2.0);
}

TEST(Interval, RejectsBadKeys) {
  IntervalResult r;
  LockKeys keys;
  keys.key_a = lock({0, 0}, 10);
  keys.key_b = lock({0, 0, 0}, 10);
  EXPECT_EQ(simulate_interval(r, keys, {}).code(), StatusCode::BadInput);
  keys.key_b = {Vec2(0, 0), Vec2(0, 0), Vec2(1, 1)};
  EXPECT_EQ(simulate_interval(r, keys, {}).code(), StatusCode::BadInput);
  keys.key_b = lock({0, 0}, 10);
  IntervalParams p;
  p.frames = 0;
  EXPECT_EQ(simulate_interval(r, keys, p).code(), StatusCode::BadParam);
}

TEST(Interval, ALockDrawnAt45DegreesStaysPutBetweenTheSameKeys) {
  // Key A is the rest state under gravity (issue 23 part 2): with the
  // springs alone a lock drawn at 45 degrees droops at once and is pulled
  // back late by the convergence torque; with key A's pose held against
  // gravity, two identical keys and a still head give a still lock.
  LockKeys k;
  for (int i = 0; i <= 7; ++i) k.key_a.push_back(Vec2(10.0 * i, -10.0 * i) / std::sqrt(2.0));
  k.key_b = k.key_a;
  IntervalParams p;
  p.frames = 12;
  IntervalResult r;
  ASSERT_TRUE(simulate_interval(r, k, p));
  double worst = 0;
  for (const auto& pose : r.joints)
    for (size_t j = 0; j < pose.size(); ++j) worst = std::max(worst, (pose[j] - k.key_a[j]).norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(Interval, LateScheduleLetsTheWindShowAndStillLandsOnKeyB) {
  // Issue 23 part 2 (eq. 3-19 as the thesis applies it): under the Late
  // schedule the lock moves on its own until its joints come near key B's,
  // so the wind shows: mid-interval (frames 6-18) the tip's mean distance
  // from where the same interval without wind puts it is clearly larger
  // than under Blend, whose convergence pulls from the first step. (The
  // distance from the straight A -> B blend of the tips does not separate
  // them: Blend reaches B's neighbourhood by half way, 28 px off the
  // straight line at this wind, Late 30 px.) Both land on key B.
  LockKeys keys;
  keys.key_a = lock({0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 12);
  keys.key_b = lock({0.3, 0.35, 0.4, 0.45, 0.5, 0.55}, 12);
  double shown[2];
  for (int which = 0; which < 2; ++which) {
    IntervalParams calm;
    calm.frames = 24;
    if (which) calm.convergence.schedule = ConvergenceSchedule::Late;
    IntervalParams windy = calm;
    windy.sim.wind.speed = 400;
    windy.sim.wind.gust_amplitude = 0.5;
    IntervalResult c, w;
    ASSERT_TRUE(simulate_interval(c, keys, calm));
    ASSERT_TRUE(simulate_interval(w, keys, windy));
    EXPECT_LT(c.final_position_error, 1e-6) << which;
    EXPECT_LT(w.final_position_error, 1e-6) << which;
    double sum = 0;
    for (int f = 6; f <= 18; ++f) sum += (w.joints[size_t(f)].back() - c.joints[size_t(f)].back()).norm();
    shown[which] = sum / 13;
  }
  std::printf("the wind's mean effect on the tip, frames 6-18: Blend %.2f px, Late %.2f px\n", shown[0], shown[1]);
  EXPECT_GT(shown[1], 1.5 * shown[0]);
}
