// SPDX-License-Identifier: Apache-2.0
// Surface estimation end to end on a disc (§4.1.3): outward vectors, a
// curl-free field, a dome.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "autoshade_test_util.h"
#include "core/autoshade/autoshade.h"

using namespace celfx;
using namespace celfx::autoshade;
using namespace celfx::autoshade::testing;

namespace {

struct Disc {
  static constexpr int kSize = 96;
  static constexpr float kCx = 48, kCy = 46, kR = 34;
  Image flats, lines;
  Disc() {
    const float c[3] = {0.9f, 0.7f, 0.6f};
    flats = disc_flats(kSize, kCx, kCy, kR, c);
    lines = line_art(kSize, kSize, 1.5f, [](float x, float y) { return circle_distance(x, y, kCx, kCy, kR); });
  }
};

// Max |curl| of the 2-channel field over pixels whose 3x3 is in region 1.
double max_curl(const AutoShadeGeometry& g) {
  double worst = 0;
  const int w = g.field.width(), h = g.field.height();
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside = inside && g.region_ids.pixel(x + dx, y + dy)[0] == 1.0f;
      if (!inside) continue;
      const double c = 0.5 * (g.field.pixel(x + 1, y)[1] - g.field.pixel(x - 1, y)[1]) -
                       0.5 * (g.field.pixel(x, y + 1)[0] - g.field.pixel(x, y - 1)[0]);
      worst = std::max(worst, std::abs(c));
    }
  return worst;
}

}  // namespace

TEST(Surface, DiscIsADomeWithOutwardVectors) {
  Disc d;
  AutoShadeGeometry g;
  AutoShadeGeometryParams p;
  ASSERT_TRUE(estimate_surface(g, d.flats.cview(), d.lines.cview(), {}, p, 2));
  std::printf("regions %d strokes %d closed %d it %d lin %d res %g conv %d\n", g.stats.regions, g.stats.strokes,
              g.stats.closed_strokes, g.stats.iterations, g.stats.linear_iterations, g.stats.residual,
              int(g.stats.converged));
  EXPECT_EQ(g.stats.regions, 1);
  EXPECT_EQ(g.stats.closed_strokes, 1);
  EXPECT_LT(max_curl(g), 1e-6);
  // Height: maximum near the centre, non-increasing along every radius.
  float best = -1;
  int bx = 0, by = 0;
  for (int y = 0; y < Disc::kSize; ++y)
    for (int x = 0; x < Disc::kSize; ++x)
      if (g.height.pixel(x, y)[0] > best) {
        best = g.height.pixel(x, y)[0];
        bx = x;
        by = y;
      }
  EXPECT_LT(std::hypot(bx + 0.5f - Disc::kCx, by + 0.5f - Disc::kCy), 3.0f);
  for (int k = 0; k < 16; ++k) {
    const float a = float(k) * 3.14159265f / 8;
    float prev = 1e9f;
    for (float r = 0; r < Disc::kR - 1; r += 1.0f) {
      const int x = int(Disc::kCx + r * std::cos(a)), y = int(Disc::kCy + r * std::sin(a));
      const float hgt = g.height.pixel(x, y)[0];
      EXPECT_LE(hgt, prev + 0.05f) << "radius " << r << " angle " << k;
      prev = std::min(prev, hgt);
    }
  }
  // Normals tilt outward.
  const float* n = g.normals.pixel(int(Disc::kCx + 25), int(Disc::kCy));
  EXPECT_GT(n[0], 0.3f);
  EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0f, 1e-5f);
}
