// SPDX-License-Identifier: Apache-2.0
// Animated gravity and wind (IntervalParams::forcing): a forcing that does
// not change is bitwise the interval without one; a wind that rises over
// the interval pushes the lock between the still air and the full wind,
// and still lands on key B; the forcing is part of the cache key; one of
// the wrong length is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/hair/interval_cache.h"
#include "interval_keys.h"

using namespace celfx;
using namespace celfx::hair;
using celfx::hair::test::keys_for;

TEST(Forcing, LinearBetweenFramesExactWhenConstant) {
  Forcing a, b;
  a.wind_speed = 0, b.wind_speed = 100;
  a.gravity = b.gravity = Vec2(0, -980);
  const std::vector<Forcing> f = {a, b, b};
  const double ft = 1.0 / 24;
  EXPECT_DOUBLE_EQ(forcing_at(f, ft, 0.5 * ft).wind_speed, 50.0);
  EXPECT_DOUBLE_EQ(forcing_at(f, ft, 1.5 * ft).wind_speed, 100.0);
  EXPECT_DOUBLE_EQ(forcing_at(f, ft, 9.0).wind_speed, 100.0);  // clamped
  EXPECT_EQ(forcing_at(f, ft, 0.37 * ft).gravity, Vec2(0, -980));
}

TEST(Forcing, ConstantIsBitwiseNoneAndAnimatedWindPushes) {
  IntervalParams p;
  p.frames = 8;
  IntervalResult plain, still, calm, windy, rising;
  ASSERT_TRUE(simulate_interval(plain, keys_for(3), p));
  Forcing f;
  f.gravity = p.sim.gravity;
  p.forcing.assign(9, f);
  ASSERT_TRUE(simulate_interval(still, keys_for(3), p));
  for (size_t k = 0; k < plain.joints.size(); ++k)
    for (size_t j = 0; j < plain.joints[k].size(); ++j) EXPECT_EQ(plain.joints[k][j], still.joints[k][j]);

  // A wind towards +x that rises from 0 to 600 px/s over the interval.
  IntervalParams w = p;
  w.forcing.clear();
  w.sim.wind.speed = 600;
  ASSERT_TRUE(simulate_interval(windy, keys_for(3), w));
  for (int k = 0; k <= 8; ++k) p.forcing[size_t(k)].wind_speed = 600.0 * k / 8;
  ASSERT_TRUE(simulate_interval(rising, keys_for(3), p));
  const double x_plain = plain.joints[4].back().x(), x_wind = windy.joints[4].back().x(),
               x_rise = rising.joints[4].back().x();
  EXPECT_GT(x_wind, x_plain + 0.5);
  EXPECT_GT(x_rise, x_plain + 0.1);
  EXPECT_LT(x_rise, x_wind - 0.1);
  EXPECT_LT(rising.final_position_error, 1e-6);

  // Part of the cache key; the wrong length is refused.
  IntervalParams q = p;
  q.forcing[3].wind_direction += 0.1;
  EXPECT_NE(interval_cache_key(keys_for(3), p), interval_cache_key(keys_for(3), q));
  q.forcing.pop_back();
  IntervalResult bad;
  const Status s = simulate_interval(bad, keys_for(3), q);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("forcing has 8 frames for 9"), std::string::npos) << s.message();
}
