// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/algo/over.h"

using namespace celfx;

TEST(Over, PremultipliedOver) {
  Image fg(Roi(0, 0, 2, 1), 4), bg(Roi(0, 0, 2, 1), 4), dst(Roi(0, 0, 2, 1), 4);
  const float f[4] = {0.25f, 0.0f, 0.0f, 0.5f}, b[4] = {0.0f, 1.0f, 0.0f, 1.0f};
  std::copy_n(f, 4, fg.pixel(0, 0));
  std::copy_n(b, 4, bg.pixel(0, 0));
  std::copy_n(b, 4, bg.pixel(1, 0));
  ASSERT_TRUE(over(dst.view(), fg.cview(), bg.cview()).is_ok());
  EXPECT_FLOAT_EQ(dst.pixel(0, 0)[0], 0.25f);
  EXPECT_FLOAT_EQ(dst.pixel(0, 0)[1], 0.5f);
  EXPECT_FLOAT_EQ(dst.pixel(0, 0)[3], 1.0f);
  EXPECT_FLOAT_EQ(dst.pixel(1, 0)[1], 1.0f) << "transparent fg shows bg";
}

TEST(Over, InPlaceAndOutsideBounds) {
  Image fg(Roi(1, 0, 2, 1), 4), bg(Roi(0, 0, 3, 1), 4);
  for (int x = 0; x < 3; ++x) bg.pixel(x, 0)[3] = 1.0f;
  fg.pixel(1, 0)[0] = 1.0f;
  fg.pixel(1, 0)[3] = 1.0f;
  ASSERT_TRUE(over(bg.view(), fg.cview(), bg.cview()).is_ok());
  EXPECT_FLOAT_EQ(bg.pixel(1, 0)[0], 1.0f);
  EXPECT_FLOAT_EQ(bg.pixel(0, 0)[3], 1.0f);
  EXPECT_FLOAT_EQ(bg.pixel(2, 0)[0], 0.0f);
}

TEST(Over, RejectsNonRgba) {
  Image a(Roi(0, 0, 1, 1), 3), b(Roi(0, 0, 1, 1), 4);
  EXPECT_FALSE(over(b.view(), a.cview(), b.cview()).is_ok());
}

TEST(MultiplyByChannel, ScalesByFactor) {
  Image src(Roi(0, 0, 2, 1), 4), fac(Roi(0, 0, 1, 1), 1), dst(Roi(0, 0, 2, 1), 4);
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 4; ++c) src.pixel(x, 0)[c] = 1.0f;
  fac.pixel(0, 0)[0] = 0.25f;
  ASSERT_TRUE(multiply_by_channel(dst.view(), src.cview(), fac.cview(), 0, 1.0f).is_ok());
  EXPECT_FLOAT_EQ(dst.pixel(0, 0)[2], 0.25f);
  EXPECT_FLOAT_EQ(dst.pixel(1, 0)[2], 1.0f) << "outside the factor's bounds reads `outside`";
}
