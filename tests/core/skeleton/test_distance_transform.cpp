// SPDX-License-Identifier: Apache-2.0
// The exact EDT against brute force on random seed sets.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/skeleton/distance_transform.h"

using namespace celfx::skeleton;

TEST(DistanceTransform, MatchesBruteForce) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 5 + trial * 3, h = 4 + (trial * 7) % 23;
    std::bernoulli_distribution is_seed(trial % 3 == 0 ? 0.01 : 0.1);
    std::vector<unsigned char> seed(size_t(w * h));
    for (auto& s : seed) s = is_seed(rng) ? 1 : 0;
    seed[size_t(trial % (w * h))] = 1;
    const FeatureTransform ft = euclidean_feature_transform(seed, w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        double best = 1e300;
        for (int c = 0; c < w * h; ++c)
          if (seed[size_t(c)]) best = std::min(best, std::hypot(double(c % w - i), double(c / w - j)));
        const size_t k = size_t(j * w + i);
        ASSERT_NEAR(ft.distance[k], best, 1e-9) << "trial " << trial << " cell " << i << "," << j;
        const int f = ft.nearest[k];
        ASSERT_GE(f, 0);
        EXPECT_TRUE(seed[size_t(f)]);
        EXPECT_NEAR(std::hypot(double(f % w - i), double(f / w - j)), best, 1e-9);
      }
  }
}

TEST(DistanceTransform, NoSeedIsInfinite) {
  const FeatureTransform ft = euclidean_feature_transform(std::vector<unsigned char>(12, 0), 4, 3);
  for (double d : ft.distance) EXPECT_TRUE(std::isinf(d));
  for (int f : ft.nearest) EXPECT_EQ(f, -1);
}
