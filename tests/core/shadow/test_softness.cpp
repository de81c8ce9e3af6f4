// SPDX-License-Identifier: Apache-2.0
// Distance fade, contact-hardening blur, matte_blur; the float fast path of the
// shared gaussian_blur on single-channel mattes.
#include <gtest/gtest.h>

#include <random>

#include "core/algo/blur.h"
#include "core/shadow/contact_hardening.h"
#include "core/shadow/distance_fade.h"
#include "core/shadow/matte_blur.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

TEST(DistanceFade, FactorRamp) {
  EXPECT_DOUBLE_EQ(distance_fade_factor(0, 10, 30, 0.8), 1.0);
  EXPECT_DOUBLE_EQ(distance_fade_factor(10, 10, 30, 0.8), 1.0);
  EXPECT_NEAR(distance_fade_factor(20, 10, 30, 0.8), 0.6, 1e-12);
  EXPECT_NEAR(distance_fade_factor(30, 10, 30, 0.8), 0.2, 1e-12);
  EXPECT_NEAR(distance_fade_factor(300, 10, 30, 0.8), 0.2, 1e-12);
  EXPECT_NEAR(distance_fade_factor(11, 10, 10, 0.5), 0.5, 1e-12) << "empty range: a step";
  EXPECT_DOUBLE_EQ(distance_fade_factor(1e9, 10, 30, 0), 1.0) << "tip fade 0: off";
}

TEST(DistanceFade, ScalesTheShadowByItsDistance) {
  Image s(Roi(0, 0, 50, 1), 1), d(Roi(0, 0, 50, 1), 2), out(Roi(0, 0, 50, 1), 1);
  for (int x = 0; x < 50; ++x) {
    s.pixel(x, 0)[0] = 0.5f;
    d.pixel(x, 0)[0] = float(x);
  }
  ASSERT_TRUE(distance_fade(out.view(), s.cview(), d.cview(), 0, 10, 30, 1.0).is_ok());
  EXPECT_FLOAT_EQ(out.pixel(5, 0)[0], 0.5f);
  EXPECT_NEAR(out.pixel(20, 0)[0], 0.25f, 1e-6);
  EXPECT_FLOAT_EQ(out.pixel(40, 0)[0], 0.0f);
  ASSERT_TRUE(distance_fade(s.view(), s.cview(), d.cview(), 0, 10, 30, 1.0).is_ok()) << "in place";
  EXPECT_TRUE(same_pixels(s, out));
}

TEST(ContactHardening, WithoutALightSizeItIsTheUniformBlur) {
  const Image s = box_alpha(Roi(0, 0, 80, 80), Roi(20, 20, 60, 60));
  Image pen(s.bounds(), 2), a(s.bounds(), 1), b(s.bounds(), 1);
  ASSERT_TRUE(contact_hardening_blur(a.view(), s.cview(), pen.cview(), 1, 0.0, 3.0, 40.0).is_ok());
  ASSERT_TRUE(gaussian_blur(b.view(), s.cview(), 3.0f, 3.0f).is_ok());
  EXPECT_TRUE(same_pixels(a, b));
}

// A straight vertical shadow edge whose penumbra ratio grows with y: the
// 10-90% ramp across the edge widens with y as 2.563 sigma(y),
// sigma(y) = sqrt(base^2 + (0.268 size ratio(y))^2).
TEST(ContactHardening, EdgeSoftensWithTheDistanceFromTheContact) {
  const Roi b(0, 0, 200, 400);
  Image s(b, 1), pen(b, 2), out(b, 1);
  for (int y = 0; y < 400; ++y)
    for (int x = 100; x < 200; ++x) s.pixel(x, y)[0] = 1.0f;
  const double size = 60.0, base = 1.0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 200; ++x) pen.pixel(x, y)[1] = float(y) / 400.0f;  // |PQ| / |QL|
  ASSERT_TRUE(contact_hardening_blur(out.view(), s.cview(), pen.cview(), 1, size, base, 16.0).is_ok());
  double last = 0;
  for (int y : {40, 120, 200, 280, 360}) {
    std::vector<double> row;
    for (int x = 0; x < 200; ++x) row.push_back(out.pixel(x, y)[0]);
    const double c = std::min(16.0, kSigmaPerPenumbraWidth * size * y / 400.0);
    const double sigma = std::sqrt(base * base + c * c);
    const double w = ramp_10_90(row);
    EXPECT_NEAR(w, 2.5631 * sigma, 0.12 * 2.5631 * sigma + 0.3) << "y " << y;
    EXPECT_GT(w, last);
    last = w;
  }
}

TEST(ContactHardening, RegionStartingBeforeTheShadowMatchesTheWholeFrame) {
  const Image s = figure_alpha(Roi(0, 0, 150, 150), 75, 20, 20, 50);
  Image pen(s.bounds(), 2);
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 150; ++x) pen.pixel(x, y)[1] = 0.002f * float(y);
  Image whole(s.bounds(), 1), part(s.bounds(), 1);
  ASSERT_TRUE(contact_hardening_blur(whole.view(), s.cview(), pen.cview(), 1, 100, 2, 20, {}, 1).is_ok());
  // Starts left of and below every non-zero shadow pixel: bitwise equal.
  const Roi r(0, 0, 120, 90);
  ASSERT_TRUE(contact_hardening_blur(part.view(), s.cview(), pen.cview(), 1, 100, 2, 20, r, 2).is_ok());
  EXPECT_TRUE(same_pixels_over(whole, part, r));
}

// The float single-channel path of gaussian_blur (core/algo) agrees with
// the RGBA path channel by channel, and keeps tiles bitwise equal when
// they start before the data.
TEST(BlurSingleChannel, AgreesWithTheMultiChannelPath) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0, 1);
  const Roi b(-10, -5, 230, 170);
  Image one(b, 1), four(b, 4);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float v = (x > 20 && x < 200 && y > 10 && y < 150) ? u(rng) : 0.0f;
      one.pixel(x, y)[0] = v;
      for (int c = 0; c < 4; ++c) four.pixel(x, y)[c] = c == 2 ? v : 0.0f;
    }
  for (float sigma : {0.7f, 2.0f, 3.0f, 9.0f, 30.0f}) {
    Image o1(b, 1), o4(b, 4), tile(b, 1);
    ASSERT_TRUE(gaussian_blur(o1.view(), one.cview(), sigma, sigma, {}, 2).is_ok());
    ASSERT_TRUE(gaussian_blur(o4.view(), four.cview(), sigma, sigma, {}, 1).is_ok());
    for (int y = b.y1; y < b.y2; ++y)
      for (int x = b.x1; x < b.x2; ++x) ASSERT_NEAR(o1.pixel(x, y)[0], o4.pixel(x, y)[2], 1e-6);
    const Roi r(b.x1, b.y1, 120, 100);  // starts before the data
    ASSERT_TRUE(gaussian_blur(tile.view(), one.cview(), sigma, sigma, r, 3).is_ok());
    EXPECT_TRUE(same_pixels_over(o1, tile, r)) << sigma;
  }
}

// matte_blur: gaussian_blur below kResampleSigma; above, resampled with the
// variance kept: unit mass, sigma^2 variance, the Gaussian's edge ramp, and
// close to gaussian_blur everywhere.
TEST(MatteBlur, IsTheGaussianBlurBelowTheResampleSigma) {
  const Image s = figure_alpha(Roi(0, 0, 120, 120), 60, 10, 20, 40);
  for (double sigma : {0.0, 1.5, 5.0, 7.9}) {
    Image a(s.bounds(), 1), b(s.bounds(), 1);
    ASSERT_TRUE(matte_blur(a.view(), s.cview(), sigma).is_ok());
    ASSERT_TRUE(gaussian_blur(b.view(), s.cview(), float(sigma), float(sigma)).is_ok());
    EXPECT_TRUE(same_pixels(a, b)) << sigma;
  }
}

class MatteBlurSigma : public ::testing::TestWithParam<double> {};

TEST_P(MatteBlurSigma, KeepsMassVarianceAndRamp) {
  const double sigma = GetParam();
  const int m = matte_blur_support(sigma), size = 2 * m + 61, c = size / 2;
  Image imp(Roi(0, 0, size, size), 1), out(imp.bounds(), 1);
  imp.pixel(c, c)[0] = 1.0f;
  ASSERT_TRUE(matte_blur(out.view(), imp.cview(), sigma).is_ok());
  double mass = 0, mx = 0, vx = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double v = out.pixel(x, y)[0];
      mass += v;
      mx += v * (x + 0.5);
    }
  mx /= mass;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) vx += out.pixel(x, y)[0] * (x + 0.5 - mx) * (x + 0.5 - mx);
  EXPECT_NEAR(mass, 1.0, 2e-3);
  EXPECT_NEAR(std::sqrt(vx / mass), sigma, 0.03 * sigma) << "the variances add up to sigma^2";
  // A step's 10-90% ramp, and the distance to gaussian_blur's result.
  const int w = 4 * m + 40;
  Image step(Roi(0, -2 * m - 10, w, 2 * m + 11), 1), a(step.bounds(), 1), b(step.bounds(), 1);
  for (int y = step.bounds().y1; y < step.bounds().y2; ++y)
    for (int x = w / 2; x < w; ++x) step.pixel(x, y)[0] = 1.0f;
  ASSERT_TRUE(matte_blur(a.view(), step.cview(), sigma).is_ok());
  ASSERT_TRUE(gaussian_blur(b.view(), step.cview(), float(sigma), float(sigma)).is_ok());
  std::vector<double> row;
  double worst = 0;
  for (int x = 0; x < w; ++x) {
    row.push_back(a.pixel(x, 0)[0]);
    worst = std::max(worst, double(std::abs(a.pixel(x, 0)[0] - b.pixel(x, 0)[0])));
  }
  EXPECT_NEAR(ramp_10_90(row), 2.5631 * sigma, 0.04 * 2.5631 * sigma);
  EXPECT_LT(worst, 0.01) << "within 1% of gaussian_blur";
}

INSTANTIATE_TEST_SUITE_P(Sigmas, MatteBlurSigma, ::testing::Values(8.0, 11.0, 20.0, 40.0, 90.0));

TEST(MatteBlur, SamePixelsForTilesStartingBeforeTheDataAndAnyThreadCount) {
  const Image s = figure_alpha(Roi(-30, -30, 300, 260), 130, 40, 40, 70);
  for (double sigma : {9.0, 33.0}) {
    Image whole(s.bounds(), 1), two(s.bounds(), 1), tile(s.bounds(), 1);
    ASSERT_TRUE(matte_blur(whole.view(), s.cview(), sigma, {}, 1).is_ok());
    ASSERT_TRUE(matte_blur(two.view(), s.cview(), sigma, {}, 2).is_ok());
    EXPECT_TRUE(same_pixels(whole, two));
    const Roi r(-30, -30, 171, 133);
    ASSERT_TRUE(matte_blur(tile.view(), s.cview(), sigma, r, 3).is_ok());
    EXPECT_TRUE(same_pixels_over(whole, tile, r)) << sigma;
    EXPECT_TRUE(all_finite(whole));
  }
}
