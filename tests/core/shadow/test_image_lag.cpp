// SPDX-License-Identifier: Apache-2.0
// Image lag (eq. 4.6): the shadow extended along Lp by Ps * T, fading.
#include <gtest/gtest.h>

#include "core/shadow/image_lag.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

// A box shadow dragged right by T = 3 copies of step 2, fade 0.5: a pixel
// between 2(k-1) and 2k past the edge is covered by copies k..T, so it is
// 1 - prod_{j=k..T} (1 - 0.5^j); beyond 2T nothing.
TEST(ImageLag, ExtendsAlongTheDirectionWithFadingWeights) {
  const Image s = box_alpha(Roi(0, 0, 60, 20), Roi(10, 5, 20, 15));
  Image d(s.bounds(), 1);
  ASSERT_TRUE(image_lag(d.view(), s.cview(), 3.0, 0.0, 2.0, 3, 0.5).is_ok());
  auto expected = [](int k) {
    double lit = 1;
    for (int j = k; j <= 3; ++j) lit *= 1 - std::pow(0.5, j);
    return 1 - lit;
  };
  EXPECT_FLOAT_EQ(d.pixel(15, 10)[0], 1.0f) << "the shadow itself";
  EXPECT_FLOAT_EQ(d.pixel(9, 10)[0], 0.0f) << "nothing against the direction";
  for (int k = 1; k <= 3; ++k)
    for (int x : {20 + 2 * (k - 1), 21 + 2 * (k - 1)}) EXPECT_NEAR(d.pixel(x, 10)[0], expected(k), 1e-6) << x;
  EXPECT_FLOAT_EQ(d.pixel(26, 10)[0], 0.0f) << "reach is step * T = 6";
  EXPECT_FLOAT_EQ(d.pixel(22, 4)[0], 0.0f) << "only along the direction";
  EXPECT_EQ(support_of(d), Roi(10, 5, 26, 15));
}

TEST(ImageLag, DiagonalFractionalStepIsMonotoneAlongTheDirection) {
  const Image s = box_alpha(Roi(-20, -20, 80, 80), Roi(10, 10, 20, 20));
  Image d(s.bounds(), 1);
  ASSERT_TRUE(image_lag(d.view(), s.cview(), 1.0, 1.0, 1.5, 4, 0.8).is_ok());
  const double reach = 1.5 * 4 / std::sqrt(2.0);  // per axis
  for (int i = 0; i < 12; ++i) EXPECT_GE(d.pixel(19 + i, 19 + i)[0], d.pixel(20 + i, 20 + i)[0] - 1e-6);
  EXPECT_GT(d.pixel(20 + int(reach) - 1, 20 + int(reach) - 1)[0], 0.0f);
  EXPECT_EQ(d.pixel(22 + int(reach), 22 + int(reach))[0], 0.0f);
  EXPECT_TRUE(image_lag_extent(Roi(10, 10, 20, 20), 1, 1, 1.5, 4).contains(support_of(d)));
  EXPECT_TRUE(image_lag_source_region(Roi(24, 24, 25, 25), 1, 1, 1.5, 4).contains(Roi(19, 19, 20, 20)));
}

TEST(ImageLag, NoLagCopiesTheShadow) {
  const Image s = figure_alpha(Roi(0, 0, 40, 40), 20, 5, 8, 12);
  for (auto [dx, dy, step, t] : {std::tuple{1.0, 0.0, 2.0, 0}, {1.0, 0.0, 0.0, 3}, {0.0, 0.0, 2.0, 3}}) {
    Image d(s.bounds(), 1);
    ASSERT_TRUE(image_lag(d.view(), s.cview(), dx, dy, step, t, 0.5).is_ok());
    EXPECT_TRUE(same_pixels(d, s));
  }
  EXPECT_EQ(image_lag_extent(Roi(1, 2, 3, 4), 0, 0, 2, 3), Roi(1, 2, 3, 4));
}

TEST(ImageLag, SamePixelsForAnyTileAndThreadCount) {
  const Image s = figure_alpha(Roi(0, 0, 90, 70), 40, 5, 12, 25);
  Image whole(s.bounds(), 1);
  ASSERT_TRUE(image_lag(whole.view(), s.cview(), -0.3, 1.0, 1.7, 6, 0.75, {}, 1).is_ok());
  Image two(s.bounds(), 1), tile(Roi(30, 20, 61, 50), 1);
  ASSERT_TRUE(image_lag(two.view(), s.cview(), -0.3, 1.0, 1.7, 6, 0.75, {}, 2).is_ok());
  ASSERT_TRUE(image_lag(tile.view(), s.cview(), -0.3, 1.0, 1.7, 6, 0.75, {}, 3).is_ok());
  EXPECT_TRUE(same_pixels(whole, two));
  EXPECT_TRUE(same_pixels_over(whole, tile, tile.bounds()));
}

TEST(ImageLag, RejectsBadArguments) {
  Image s(Roi(0, 0, 4, 4), 1), d(Roi(0, 0, 4, 4), 1), rgba(Roi(0, 0, 4, 4), 4);
  EXPECT_EQ(image_lag(d.view(), s.cview(), NAN, 0, 1, 2, 0.5).code(), StatusCode::BadParam);
  EXPECT_EQ(image_lag(d.view(), s.cview(), 1, 0, 1, -1, 0.5).code(), StatusCode::BadParam);
  EXPECT_EQ(image_lag(d.view(), s.cview(), 1, 0, 1, 2, 1.5).code(), StatusCode::BadParam);
  EXPECT_EQ(image_lag(rgba.view(), s.cview(), 1, 0, 1, 2, 0.5).code(), StatusCode::BadInput);
}
