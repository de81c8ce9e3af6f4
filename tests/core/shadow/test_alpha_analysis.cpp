// SPDX-License-Identifier: Apache-2.0
// Lowest opaque row (§4.2.23), median point (§4.2.32), bounds, and the
// distance opacity of eq. 4.3.
#include <gtest/gtest.h>

#include <random>

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/opacity.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

TEST(AlphaAnalysis, LowestOpaqueRow) {
  Image a = box_alpha(Roi(0, -10, 30, 40), Roi(5, 7, 20, 30));
  EXPECT_EQ(lowest_opaque_row(a.cview(), 0), 7);
  a.pixel(10, 3)[0] = 0.4f;  // antialiased fringe below: not opaque at 0.5
  EXPECT_EQ(lowest_opaque_row(a.cview(), 0), 7);
  EXPECT_EQ(lowest_opaque_row(a.cview(), 0, 0.3f), 3);
  a.pixel(2, -9)[0] = 1.0f;  // rows grow up: -9 is lower
  EXPECT_EQ(lowest_opaque_row(a.cview(), 0), -9);
  EXPECT_FALSE(lowest_opaque_row(Image(Roi(0, 0, 9, 9), 1).cview(), 0)) << "empty alpha has no ground";
  EXPECT_FALSE(lowest_opaque_row(ConstImageView(), 0));
}

TEST(AlphaAnalysis, ReadsTheGivenChannelAndIgnoresNan) {
  Image rgba = figure_alpha(Roi(0, 0, 40, 60), 20, 12, 8, 20, 4);
  rgba.pixel(3, 2)[3] = NAN;
  rgba.pixel(4, 2)[3] = INFINITY;
  const AlphaAnalysis a = analyse_alpha(rgba.cview(), 3);
  EXPECT_EQ(a.lowest_row, 12);
  EXPECT_EQ(a.bounds, Roi(12, 12, 28, 52));
  ASSERT_TRUE(a.median);
  EXPECT_NEAR(a.median->x, 20, 1e-9);
  EXPECT_NEAR(a.median->y, 32, 1e-9);
}

TEST(AlphaAnalysis, MedianOfABoxIsItsCentre) {
  const Image a = box_alpha(Roi(-5, -5, 50, 50), Roi(10, 4, 21, 30));
  const auto m = alpha_median_point(a.cview(), 0);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->x, 15.5, 1e-12);
  EXPECT_NEAR(m->y, 17.0, 1e-12);
  EXPECT_FALSE(alpha_median_point(Image(Roi(0, 0, 5, 5), 1).cview(), 0));
}

TEST(AlphaAnalysis, MedianIsTheMedianNotTheMean) {
  // Most mass in a column at x = 2, a far outlier at x = 40: the mean moves
  // far, the median stays in the heavy column.
  Image a(Roi(0, 0, 50, 10), 1);
  for (int y = 0; y < 10; ++y) a.pixel(2, y)[0] = 1.0f;
  for (int y = 0; y < 4; ++y) a.pixel(40, y)[0] = 1.0f;
  const auto m = alpha_median_point(a.cview(), 0);
  ASSERT_TRUE(m);
  EXPECT_GE(m->x, 2.0);
  EXPECT_LE(m->x, 3.0);
}

// Property: translating the alpha translates the median by the same amount,
// over many random shapes and shifts.
TEST(AlphaAnalysis, MedianFollowsTranslation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> shift(-20, 20);
  for (int i = 0; i < 50; ++i) {
    const Roi bounds(-40, -40, 120, 120);
    const double cx = 30 + 30 * u(rng), feet = 10 * u(rng), rx = 4 + 10 * u(rng), ry = 6 + 20 * u(rng);
    const int dx = shift(rng), dy = shift(rng);
    const Image a = figure_alpha(bounds, cx, feet, rx, ry), b = figure_alpha(bounds, cx + dx, feet + dy, rx, ry);
    const auto ma = alpha_median_point(a.cview(), 0), mb = alpha_median_point(b.cview(), 0);
    ASSERT_TRUE(ma && mb);
    EXPECT_NEAR(mb->x - ma->x, dx, 1e-9);
    EXPECT_NEAR(mb->y - ma->y, dy, 1e-9);
    EXPECT_EQ(*lowest_opaque_row(b.cview(), 0) - *lowest_opaque_row(a.cview(), 0), dy);
  }
}

TEST(AlphaAnalysis, SameResultOnAnyThreadCount) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  Image a(Roi(3, -7, 203, 301), 1);
  for (int y = -7; y < 301; ++y)
    for (int x = 3; x < 203; ++x) a.pixel(x, y)[0] = u(rng) < 0.3f ? u(rng) : 0.0f;
  const AlphaAnalysis one = analyse_alpha(a.cview(), 0, 0.5f, 1);
  for (int nt : {2, 3, 8}) {
    const AlphaAnalysis n = analyse_alpha(a.cview(), 0, 0.5f, nt);
    EXPECT_EQ(n.bounds, one.bounds);
    EXPECT_EQ(n.lowest_row, one.lowest_row);
    ASSERT_TRUE(n.median && one.median);
    EXPECT_EQ(n.median->x, one.median->x);
    EXPECT_EQ(n.median->y, one.median->y);
  }
}

TEST(DistanceOpacity, FollowsEquation43) {
  // ground 100, top 1100: d = (lowest - 100) / 1000.
  EXPECT_DOUBLE_EQ(distance_opacity(0.8, 100, 100, 1100), 0.8);
  EXPECT_DOUBLE_EQ(distance_opacity(0.8, 350, 100, 1100), 0.8 * 0.75);
  EXPECT_DOUBLE_EQ(distance_opacity(0.8, 600, 100, 1100), 0.4);
  EXPECT_DOUBLE_EQ(distance_opacity(0.8, 1100, 100, 1100), 0.0);
  EXPECT_DOUBLE_EQ(distance_opacity(0.8, 5000, 100, 1100), 0.0) << "d clamped to 1";
  EXPECT_DOUBLE_EQ(distance_opacity(0.8, 20, 100, 1100), 0.8) << "below the ground: d clamped to 0";
  EXPECT_DOUBLE_EQ(distance_opacity(1.7, 100, 100, 1100), 1.0) << "Iv clamped to 1";
  EXPECT_DOUBLE_EQ(distance_opacity(0.5, 100, 100, 100), 0.5) << "top at the ground";
  EXPECT_DOUBLE_EQ(distance_opacity(0.5, 101, 100, 100), 0.0);
  EXPECT_DOUBLE_EQ(distance_opacity(0.5, NAN, 100, 1100), 0.0);
}
