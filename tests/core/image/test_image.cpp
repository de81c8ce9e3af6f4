// SPDX-License-Identifier: Apache-2.0
// Image::crop and nonzero_bounds: property tests over random sparse images
// against a plain scan of every pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/image/image.h"

namespace celfx {
namespace {

Roi brute_nonzero_bounds(ConstImageView v) {
  Roi r(v.bounds().x2, v.bounds().y2, v.bounds().x1, v.bounds().y1);
  bool any = false;
  for (int y = v.bounds().y1; y < v.bounds().y2; ++y)
    for (int x = v.bounds().x1; x < v.bounds().x2; ++x)
      for (int c = 0; c < v.nchannels(); ++c)
        if (!(v.pixel(x, y)[c] == 0.0f)) {
          any = true;
          r = Roi(std::min(r.x1, x), std::min(r.y1, y), std::max(r.x2, x + 1), std::max(r.y2, y + 1));
        }
  return any ? r : Roi();
}

TEST(NonzeroBounds, MatchesAScanOfEveryPixelOnRandomSparseImages) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 1 + int(rng() % 40), h = 1 + int(rng() % 40), nc = 1 + int(rng() % 4);
    const int x0 = int(rng() % 21) - 10, y0 = int(rng() % 21) - 10;
    Image img(Roi(x0, y0, x0 + w, y0 + h), nc);
    const int n = int(rng() % 5);  // 0 to 4 values, some of them -0, NaN or Inf
    for (int k = 0; k < n; ++k) {
      const float kinds[] = {0.5f, -0.0f, std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity(), 1e-30f};
      img.pixel(x0 + int(rng() % w), y0 + int(rng() % h))[rng() % nc] = kinds[rng() % 5];
    }
    EXPECT_EQ(nonzero_bounds(img.cview()), brute_nonzero_bounds(img.cview())) << "trial " << trial;
  }
}

TEST(NonzeroBounds, AllZeroIsEmptyAndMinusZeroCountsAsZero) {
  Image img(Roi(0, 0, 8, 8), 3);
  EXPECT_TRUE(nonzero_bounds(img.cview()).empty());
  img.pixel(2, 3)[1] = -0.0f;
  EXPECT_TRUE(nonzero_bounds(img.cview()).empty());
  img.pixel(2, 3)[1] = 1.0f;
  EXPECT_EQ(nonzero_bounds(img.cview()), Roi(2, 3, 3, 4));
}

TEST(ImageCrop, KeepsEveryPixelOfTheCroppedRegionWhereItWas) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + int(rng() % 30), h = 1 + int(rng() % 30), nc = 1 + int(rng() % 4);
    const Roi b(int(rng() % 9) - 4, int(rng() % 9) - 4, 0, 0);
    Image img(Roi(b.x1, b.y1, b.x1 + w, b.y1 + h), nc);
    std::uniform_real_distribution<float> u(-1, 1);
    for (int y = img.bounds().y1; y < img.bounds().y2; ++y)
      for (int x = img.bounds().x1; x < img.bounds().x2; ++x)
        for (int c = 0; c < nc; ++c) img.pixel(x, y)[c] = u(rng);
    const Image before = img;
    const int cx = b.x1 + int(rng() % (w + 4)) - 2, cy = b.y1 + int(rng() % (h + 4)) - 2;
    const Roi r(cx, cy, cx + int(rng() % (w + 2)), cy + int(rng() % (h + 2)));
    img.crop(r);
    const Roi keep = roi_intersection(before.bounds(), r);
    if (keep.empty()) {
      EXPECT_TRUE(img.empty()) << "trial " << trial;
      continue;
    }
    ASSERT_EQ(img.bounds(), keep) << "trial " << trial;
    EXPECT_EQ(img.npixels_bytes(), size_t(keep.npixels()) * size_t(nc) * sizeof(float));
    for (int y = keep.y1; y < keep.y2; ++y)
      for (int x = keep.x1; x < keep.x2; ++x)
        for (int c = 0; c < nc; ++c) ASSERT_EQ(img.pixel(x, y)[c], before.pixel(x, y)[c]) << "trial " << trial;
  }
}

// sample_bilinear: a pixel's value at its centre, the mean of four at their
// common corner, linear along a row, 0 beyond the image (half-way at its
// edge's centre line) and for a non-finite pixel.
TEST(SampleBilinear, PixelCentresCornersAndEdges) {
  Image img(Roi(10, 20, 12, 22), 2);
  const float v[4] = {1, 2, 3, 4};  // (10,20) (11,20) (10,21) (11,21)
  for (int k = 0; k < 4; ++k) img.pixel(10 + k % 2, 20 + k / 2)[1] = v[k];
  const ConstImageView c = img.cview();
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 1, 10.5, 20.5), 1.0);
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 1, 11.5, 21.5), 4.0);
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 1, 11.0, 21.0), 2.5);
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 1, 10.75, 20.5), 1.25);
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 1, 10.0, 20.5), 0.5);  // half-way to the outside's 0
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 1, 30.0, 30.0), 0.0);
  EXPECT_DOUBLE_EQ(sample_bilinear(c, 0, 11.0, 21.0), 0.0);
  img.pixel(10, 20)[1] = std::nanf("");
  EXPECT_DOUBLE_EQ(sample_bilinear(img.cview(), 1, 10.5, 20.5), 0.0);
}

}  // namespace
}  // namespace celfx
