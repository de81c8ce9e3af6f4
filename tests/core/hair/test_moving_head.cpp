// SPDX-License-Identifier: Apache-2.0
// A moving head drives the base (§3.2, moving base): the root follows the
// head's motion from key A's root and still lands on key B's; a still head
// gives bitwise the interval without one; the head is part of the cache key.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/hair/interval_cache.h"

using namespace celfx;
using namespace celfx::hair;

namespace {

LockKeys hanging() {
  LockKeys k;
  k.key_a = {Vec2(0, 0), Vec2(0, -10), Vec2(0, -20), Vec2(0, -30)};
  k.key_b = {Vec2(0, 0), Vec2(3, -10), Vec2(6, -19), Vec2(9, -28)};
  return k;
}

}  // namespace

TEST(MovingHead, SplineOffsetIsZeroAtTheKeysAndFollowsTheHead) {
  // A head that goes right by 40 px and back: the offset is the head's
  // displacement (its total is 0, so the ease takes nothing off).
  const std::vector<Vec2> head = {Vec2(0, 0), Vec2(10, 0), Vec2(20, 0), Vec2(30, 0), Vec2(40, 0),
                                  Vec2(30, 0), Vec2(20, 0), Vec2(10, 0), Vec2(0, 0)};
  const double ft = 1.0 / 24, span = 8 * ft;
  for (int f = 0; f <= 8; ++f) {
    const HeadOffset o = head_offset(head, ft, f * ft, 0.3, 0, 0, span);
    EXPECT_NEAR(o.position.x(), head[size_t(f)].x(), 1e-9) << f;  // interpolates the frames
  }
  // Velocity: the derivative of the position (central difference).
  const double t = 2.3 * ft, dt = 1e-6;
  const HeadOffset a = head_offset(head, ft, t - dt, 0, 0, 0, span), b = head_offset(head, ft, t + dt, 0, 0, 0, span);
  const HeadOffset m = head_offset(head, ft, t, 0, 0, 0, span);
  EXPECT_NEAR(m.velocity.x(), (b.position.x() - a.position.x()) / (2 * dt), 1e-3);
  EXPECT_NEAR(m.acceleration.x(), (b.velocity.x() - a.velocity.x()) / (2 * dt), 1e-1);
  EXPECT_NEAR(m.velocity.x(), 240.0, 1e-6);  // 10 px a frame at 24 fps on the straight part
}

TEST(MovingHead, StillHeadIsBitwiseNoHead) {
  IntervalParams p;
  p.frames = 8;
  IntervalResult plain, still;
  ASSERT_TRUE(simulate_interval(plain, hanging(), p));
  p.head.assign(9, Vec2(17, 5));
  ASSERT_TRUE(simulate_interval(still, hanging(), p));
  ASSERT_EQ(plain.joints.size(), still.joints.size());
  for (size_t f = 0; f < plain.joints.size(); ++f)
    for (size_t j = 0; j < plain.joints[f].size(); ++j) EXPECT_EQ(plain.joints[f][j], still.joints[f][j]);
}

TEST(MovingHead, RootFollowsTheHeadAndLandsOnKeyB) {
  IntervalParams p;
  p.frames = 8;
  IntervalResult plain, moved;
  ASSERT_TRUE(simulate_interval(plain, hanging(), p));
  for (int f = 0; f <= 8; ++f) p.head.push_back(Vec2(f <= 4 ? 10.0 * f : 10.0 * (8 - f), 0));
  ASSERT_TRUE(simulate_interval(moved, hanging(), p));
  // The root: the still interval's root plus the head's displacement.
  for (int f = 0; f <= 8; ++f)
    EXPECT_NEAR((moved.joints[size_t(f)][0] - plain.joints[size_t(f)][0]).x(), p.head[size_t(f)].x(), 1e-6) << f;
  // Moving at a steady speed from the start (frames 0-3) the chain moves
  // with the head (Galilean); after the head turns back (frame 4) the tip
  // lags (inertia); it still lands on B.
  EXPECT_NEAR(moved.joints[3].back().x() - plain.joints[3].back().x(), p.head[3].x(), 1e-6);
  EXPECT_GT(std::abs(moved.joints[6].back().x() - plain.joints[6].back().x() - p.head[6].x()), 0.5);
  EXPECT_LT(moved.final_position_error, 1e-6);
  // Part of the cache key; a head of the wrong length is refused.
  IntervalParams q = p;
  q.head[4].x() += 1;
  EXPECT_NE(interval_cache_key(hanging(), p), interval_cache_key(hanging(), q));
  q.head.pop_back();
  IntervalResult bad;
  const Status s = simulate_interval(bad, hanging(), q);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("the head has 8 points for 9 frames"), std::string::npos) << s.message();
}
