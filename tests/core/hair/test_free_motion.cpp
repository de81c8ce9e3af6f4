// SPDX-License-Identifier: Apache-2.0
// The free motion from one key (core/hair/free_motion.h, thesis §5.2's
// second case): facts of a hanging chain that do not come from the code,
// namely rest with nothing acting, a drawn pose that holds under gravity,
// the lag, overshoot and settling of hair under a head that moves and
// stops, and a run that is the prefix of any longer one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hair/free_motion.h"
#include "core/hair/key_plan.h"

using namespace celfx;
using namespace celfx::hair;

namespace {

// A straight lock of `links` links of 10 px from `root` at `angle` (rad).
std::vector<Vec2> straight(Vec2 root, double angle, int links = 7) {
  std::vector<Vec2> j{root};
  for (int i = 0; i < links; ++i) j.push_back(j.back() + 10.0 * Vec2(std::cos(angle), std::sin(angle)));
  return j;
}

double max_offset(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Vec2 shift = Vec2(0, 0)) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i] - shift).norm());
  return m;
}

// A head that moves 200 px right over frames 0..24 (a smoothstep: still at
// both ends) and then stays, `frames` + 2 points.
std::vector<Vec2> move_and_stop(int frames) {
  std::vector<Vec2> head;
  for (int f = 0; f <= frames + 1; ++f) {
    const double s = std::min(1.0, f / 24.0);
    head.push_back(Vec2(500 + 200 * s * s * (3 - 2 * s), 400));
  }
  return head;
}

}  // namespace

TEST(FreeMotion, NothingActingStaysAtTheKeyExactly) {
  const std::vector<Vec2> key = straight(Vec2(100, 300), -1.2);
  IntervalParams p;
  p.frames = 48;
  p.sim.gravity = Vec2(0, 0);
  p.head.assign(50, Vec2(7, 7));  // a still head
  IntervalResult r;
  ASSERT_TRUE(simulate_free_motion(r, key, p));
  ASSERT_EQ(r.joints.size(), 49u);
  EXPECT_LT(max_offset(r.joints[0], key), 1e-9);
  for (const auto& pose : r.joints)
    for (size_t j = 0; j < key.size(); ++j) EXPECT_EQ(pose[j], r.joints[0][j]);
}

TEST(FreeMotion, ADrawnPoseHoldsUnderGravity) {
  // Drawn at 45 degrees and curled: with the springs alone gravity would
  // pull both down; the key is the rest state, so they stay as drawn.
  std::vector<Vec2> curled{Vec2(0, 0)};
  for (int i = 0; i < 7; ++i) curled.push_back(curled.back() + 10.0 * Vec2(std::cos(-0.3 * i), std::sin(-0.3 * i)));
  for (const std::vector<Vec2>& key : {straight(Vec2(0, 0), -M_PI / 4), curled}) {
    IntervalParams p;
    p.frames = 48;
    IntervalResult r;
    ASSERT_TRUE(simulate_free_motion(r, key, p));
    for (const auto& pose : r.joints) EXPECT_LT(max_offset(pose, key), 1e-6);
  }
}

TEST(FreeMotion, HairLagsOvershootsAndSettlesUnderAMovingHead) {
  const std::vector<Vec2> key = straight(Vec2(500, 400), -M_PI / 2);  // hanging from the head
  IntervalParams p;
  p.frames = 144;  // 6 s
  p.head = move_and_stop(p.frames);
  IntervalResult r;
  ASSERT_TRUE(simulate_free_motion(r, key, p));
  auto tip_offset = [&](int f) { return r.joints[size_t(f)].back().x() - r.joints[size_t(f)].front().x(); };
  // The root follows the head exactly.
  for (int f = 0; f <= p.frames; ++f) EXPECT_NEAR(r.joints[size_t(f)].front().x(), p.head[size_t(f)].x(), 1e-9) << f;
  // Moving right, the tip trails the root (hangs to the left of it).
  for (int f = 4; f <= 20; ++f) EXPECT_LT(tip_offset(f), -3.0) << f;
  // After the stop it swings past the root to the right.
  double past = -1e9;
  for (int f = 25; f <= 48; ++f) past = std::max(past, tip_offset(f));
  EXPECT_GT(past, 3.0);
  // And settles back to the key pose hanging from the new root (the air's
  // drag takes its energy: 5 s after the stop).
  EXPECT_LT(max_offset(r.joints.back(), key, Vec2(200, 0)), 0.5);
}

TEST(FreeMotion, ARunIsThePrefixOfAnyLongerRun) {
  const std::vector<Vec2> key = straight(Vec2(500, 400), -1.4);
  IntervalParams shorter, longer;
  shorter.frames = 24, longer.frames = 48;
  const std::vector<Vec2> head = move_and_stop(48);
  longer.head = head;
  shorter.head.assign(head.begin(), head.begin() + 26);  // one frame beyond its last
  Forcing calm, windy;
  windy.wind_speed = 300;
  windy.gust_amplitude = 0.5;
  for (int f = 0; f <= 49; ++f) longer.forcing.push_back(f < 10 ? calm : windy);
  shorter.forcing.assign(longer.forcing.begin(), longer.forcing.begin() + 26);
  shorter.impulses = longer.impulses = {linkage::Impulse{3, 0.5, Vec2(0, 40), 0.5}};
  IntervalResult a, b;
  ASSERT_TRUE(simulate_free_motion(a, key, shorter));
  ASSERT_TRUE(simulate_free_motion(b, key, longer));
  for (size_t f = 0; f < a.joints.size(); ++f)
    for (size_t j = 0; j < key.size(); ++j) ASSERT_EQ(a.joints[f][j], b.joints[f][j]) << f << " " << j;
  EXPECT_GT(max_offset(b.joints[24], key), 5.0);  // and it did move
}

TEST(FreeMotion, WindBlowsTheTipDownwind) {
  const std::vector<Vec2> key = straight(Vec2(0, 0), -M_PI / 2);
  IntervalParams p;
  p.frames = 24;
  p.sim.wind.speed = 400;  // towards +x (direction 0)
  IntervalResult r;
  ASSERT_TRUE(simulate_free_motion(r, key, p));
  EXPECT_GT(r.joints.back().back().x(), 2.0);
}

TEST(FreeMotion, BadInputFails) {
  IntervalParams p;
  IntervalResult r;
  EXPECT_FALSE(simulate_free_motion(r, {Vec2(0, 0)}, p));
  EXPECT_FALSE(simulate_free_motion(r, {Vec2(0, 0), Vec2(0, 0)}, p));  // coincident joints
  p.head.assign(3, Vec2(0, 0));  // under frames + 1
  EXPECT_FALSE(simulate_free_motion(r, straight(Vec2(0, 0), -1), p));
}

TEST(FreeMotion, PlanRunsDoubleUntilTheTimeIsIn) {
  EXPECT_EQ(free_plan_frames(10, 10), 24);
  EXPECT_EQ(free_plan_frames(10, 34), 24);
  EXPECT_EQ(free_plan_frames(10, 34.5), 48);
  EXPECT_EQ(free_plan_frames(10, 60), 96);
}
