// SPDX-License-Identifier: Apache-2.0
// Property tests of gaussian_blur over many sigmas, regions and thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/algo/blur.h"

using namespace celfx;

namespace {

Image impulse(int size, int nch) {
  Image img(Roi(0, 0, size, size), nch);
  for (int c = 0; c < nch; ++c) img.pixel(size / 2, size / 2)[c] = 1.0f;
  return img;
}

Image noise(const Roi& r, int nch, unsigned seed) {
  Image img(r, nch);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      for (int c = 0; c < nch; ++c) img.pixel(x, y)[c] = u(rng);
  return img;
}

}  // namespace

class BlurSigma : public ::testing::TestWithParam<float> {};

// The response to an impulse is the sampled Gaussian: unit mass, the right
// variance, symmetric, peak close to 1 / (2 pi sigma^2).
TEST_P(BlurSigma, ImpulseResponseIsGaussian) {
  const float sigma = GetParam();
  const int size = 2 * gaussian_blur_support(sigma) + 41;
  Image src = impulse(size, 1), dst(src.bounds(), 1);
  ASSERT_TRUE(gaussian_blur(dst.view(), src.cview(), sigma, sigma).is_ok());
  double mass = 0, var_x = 0;
  const int c = size / 2;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double v = dst.pixel(x, y)[0];
      mass += v;
      var_x += v * (x - c) * (x - c);
    }
  EXPECT_NEAR(mass, 1.0, 2e-3);
  EXPECT_NEAR(std::sqrt(var_x / mass), sigma, 0.03 * sigma + 0.05);
  EXPECT_NEAR(dst.pixel(c - 3, c)[0], dst.pixel(c + 3, c)[0], 1e-4);
  EXPECT_NEAR(dst.pixel(c, c - 2)[0], dst.pixel(c, c + 2)[0], 1e-4);
  const double peak = 1.0 / (2.0 * M_PI * sigma * sigma);
  EXPECT_NEAR(dst.pixel(c, c)[0], peak, 0.08 * peak);
}

INSTANTIATE_TEST_SUITE_P(Sigmas, BlurSigma, ::testing::Values(0.5f, 1.0f, 2.0f, 2.9f, 3.0f, 5.0f, 10.0f, 25.0f, 40.0f));

TEST(Blur, SameResultOnAnyThreadCount) {
  Image src = noise(Roi(-7, 3, 121, 90), 4, 1);
  for (float sigma : {1.5f, 6.0f}) {
    Image a(src.bounds(), 4), b(src.bounds(), 4);
    ASSERT_TRUE(gaussian_blur(a.view(), src.cview(), sigma, sigma, {}, 1).is_ok());
    for (int nt : {2, 3, 7}) {
      ASSERT_TRUE(gaussian_blur(b.view(), src.cview(), sigma, sigma, {}, nt).is_ok());
      ASSERT_EQ(0, std::memcmp(a.data(), b.data(), a.npixels_bytes()));
    }
  }
}

TEST(Blur, RegionMatchesFullFrame) {
  Image src = noise(Roi(0, 0, 200, 150), 4, 2);
  for (float sigma : {2.0f, 8.0f}) {
    Image full(src.bounds(), 4), part(src.bounds(), 4);
    ASSERT_TRUE(gaussian_blur(full.view(), src.cview(), sigma, sigma).is_ok());
    const Roi roi(60, 40, 130, 100);
    ASSERT_TRUE(gaussian_blur(part.view(), src.cview(), sigma, sigma, roi).is_ok());
    for (int y = roi.y1; y < roi.y2; ++y)
      for (int x = roi.x1; x < roi.x2; ++x)
        for (int c = 0; c < 4; ++c) ASSERT_NEAR(full.pixel(x, y)[c], part.pixel(x, y)[c], 2e-5) << x << "," << y;
    EXPECT_EQ(part.pixel(10, 10)[0], 0.0f) << "pixels outside roi are untouched";
  }
}

TEST(Blur, ZeroSigmaCopiesAndAxesAreSeparate) {
  Image src = noise(Roi(0, 0, 64, 48), 2, 3), dst(src.bounds(), 2);
  ASSERT_TRUE(gaussian_blur(dst.view(), src.cview(), 0, 0).is_ok());
  EXPECT_EQ(0, std::memcmp(src.data(), dst.data(), src.npixels_bytes()));
  // Blur along x only: each column of a horizontal edge keeps its values.
  Image edge(Roi(0, 0, 32, 32), 1), out(edge.bounds(), 1);
  for (int y = 16; y < 32; ++y)
    for (int x = 0; x < 32; ++x) edge.pixel(x, y)[0] = 1;
  ASSERT_TRUE(gaussian_blur(out.view(), edge.cview(), 4.0f, 0.0f, Roi(8, 0, 24, 32)).is_ok());
  EXPECT_NEAR(out.pixel(16, 20)[0], 1.0f, 1e-5);
  EXPECT_NEAR(out.pixel(16, 10)[0], 0.0f, 1e-6);
}

TEST(Blur, EdgeRampWidensWithSigma) {
  // Width of the 10%-90% ramp of a blurred step is 2 * 1.2816 sigma.
  for (float sigma : {2.0f, 5.0f, 20.0f}) {
    const int w = 4 * gaussian_blur_support(sigma) + 20;
    Image tall(Roi(0, -200, w, 201), 1), tout(tall.bounds(), 1);
    for (int y = -200; y < 201; ++y)
      for (int x = w / 2; x < w; ++x) tall.pixel(x, y)[0] = 1;
    ASSERT_TRUE(gaussian_blur(tout.view(), tall.cview(), sigma, 0.0f).is_ok());
    double x10 = 0, x90 = 0;
    for (int x = 1; x < w; ++x) {
      float a = tout.pixel(x - 1, 0)[0], b = tout.pixel(x, 0)[0];
      if (a < 0.1f && b >= 0.1f) x10 = x - 1 + (0.1 - a) / (b - a);
      if (a < 0.9f && b >= 0.9f) x90 = x - 1 + (0.9 - a) / (b - a);
    }
    EXPECT_NEAR(x90 - x10, 2 * 1.2816 * sigma, 0.05 * sigma + 0.2) << "sigma " << sigma;
  }
}

TEST(Blur, RejectsBadArguments) {
  Image src(Roi(0, 0, 8, 8), 4), dst(src.bounds(), 4), one(src.bounds(), 1);
  EXPECT_EQ(gaussian_blur(dst.view(), src.cview(), NAN, 1).code(), StatusCode::BadParam);
  EXPECT_EQ(gaussian_blur(dst.view(), src.cview(), -1, 1).code(), StatusCode::BadParam);
  EXPECT_EQ(gaussian_blur(dst.view(), src.cview(), 1e6f, 1).code(), StatusCode::BadParam);
  EXPECT_FALSE(gaussian_blur(dst.view(), one.cview(), 1, 1).is_ok());
  EXPECT_FALSE(gaussian_blur(dst.view(), src.cview(), 1, 1, Roi(0, 0, 20, 20)).is_ok());
}
