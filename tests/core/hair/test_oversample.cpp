// SPDX-License-Identifier: Apache-2.0
// featureOversample k simulates the same interval at k times the frame
// rate (issue 23 part 2), not k times as long: under a moving head, the
// oversampled simulation's every k-th frame is the plain simulation's frame
// (before selection), to within what the denser sampling of the head's
// spline changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/hair/interval_cache.h"
#include "core/hair/interval_plan.h"
#include "core/io/exr_io.h"

using namespace celfx;
using namespace celfx::hair;

namespace {

Image key_rgba(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "/hair/keys.%04d.exr", frame);
  LayerSet set;
  EXPECT_TRUE(read_layers(set, std::string(CELFX_TEST_DATA) + name));
  const Layer* main = set.main();
  return main ? image_copy(main->image.cview()) : Image(Roi(0, 0, 1, 1), 4);
}

// The head 40 px right and back over the interval (frames 1..13), smooth.
Vec2 head_at(double t) { return Vec2(82 + 40 * std::sin(M_PI * (t - 1) / 12), 140); }

}  // namespace

TEST(FeatureOversample, SimulatesTheSameIntervalAtKTimesTheFrameRate) {
  const Image a = key_rgba(1), b = key_rgba(13);
  std::vector<std::vector<std::vector<Vec2>>> sims[2];
  for (int run = 0; run < 2; ++run) {
    const int k = run ? 3 : 1;
    HairParams p;
    p.auto_anchor = false;
    p.feature_oversample = k;
    sample_interval_paths(p, 1, 13, [](double t) { return AnimatedValues{head_at(t), Forcing{}}; });
    IntervalCache cache;
    IntervalPlan plan;
    ASSERT_TRUE(build_interval_plan(plan, a.cview(), b.cview(), 1, 13, p, cache));
    for (const auto& lock : plan.locks) sims[run].push_back(lock->simulation->joints);
  }
  ASSERT_EQ(sims[0].size(), sims[1].size());
  double worst = 0, moved = 0;
  for (size_t l = 0; l < sims[0].size(); ++l) {
    ASSERT_EQ(sims[0][l].size(), 13u);
    ASSERT_EQ(sims[1][l].size(), 37u);
    for (size_t f = 0; f < 13; ++f)
      for (size_t j = 0; j < sims[0][l][f].size(); ++j) {
        worst = std::max(worst, (sims[0][l][f][j] - sims[1][l][3 * f][j]).norm());
        moved = std::max(moved, (sims[0][l][f][j] - sims[0][l][0][j]).norm());
      }
  }
  std::printf("oversampled 3x vs plain: %.3f px apart at most, the locks moving %.1f px\n", worst, moved);
  EXPECT_GT(moved, 20.0);  // the locks do move
  // Catmull-Rom through 37 head samples instead of 13: the base's path and
  // acceleration differ a little between the samples.
  EXPECT_LT(worst, 1.0) << worst;
}
