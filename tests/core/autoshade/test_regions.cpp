// SPDX-License-Identifier: Apache-2.0
// Regions from flats, line strength from line art.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "autoshade_test_util.h"
#include "core/autoshade/regions.h"

using namespace celfx;
using namespace celfx::autoshade;
using namespace celfx::autoshade::testing;

TEST(AutoShadeRegions, ToleranceAbsorbsAntialiasing) {
  // Two flats split by a slanted edge, antialiased over ~2 pixels, with
  // noise below the tolerance: exactly two regions, every pixel in one.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> noise(-0.01f, 0.01f);
  const float a[3] = {0.9f, 0.6f, 0.5f}, b[3] = {0.2f, 0.3f, 0.8f};
  const Image flats = paint(64, 64, [&](float x, float y, float* p) {
    const float t = std::clamp((x - 0.3f * y - 20.0f) * 0.5f + 0.5f, 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c) p[c] = a[c] * (1 - t) + b[c] * t + noise(rng);
    p[3] = 1;
  });
  const std::vector<uint8_t> no_lines(64 * 64, 0);
  const Regions r = find_regions(flats.cview(), no_lines, 0.04f, 16, 0.5f);
  EXPECT_EQ(r.count, 2);
  for (int32_t l : r.labels) EXPECT_NE(l, kNoRegion);
  // With no tolerance the noise shatters the flats into specks.
  EXPECT_NE(find_regions(flats.cview(), no_lines, 0.0f, 1, 0.5f).count, 2);
}

TEST(AutoShadeRegions, LinePixelsJoinTheNearestRegionAndBackgroundIsNone) {
  const float c[3] = {0.8f, 0.8f, 0.2f};
  const Image flats = disc_flats(48, 24, 24, 15, c);
  const Image lines = line_art(48, 48, 1.5f, [](float x, float y) { return circle_distance(x, y, 24, 24, 15); });
  const std::vector<float> st = line_strength(lines.cview(), LinesFrom::Auto);
  std::vector<uint8_t> line(st.size());
  for (size_t i = 0; i < st.size(); ++i) line[i] = st[i] >= 0.5f;
  const Regions r = find_regions(flats.cview(), line, 0.04f, 16, 0.5f);
  EXPECT_EQ(r.count, 1);
  const GridShape s = r.shape;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const float d = circle_distance(float(x) + 0.5f, float(y) + 0.5f, 24, 24, 15);
      if (line[s.index(x, y)]) {
        EXPECT_EQ(r.labels[s.index(x, y)], 0) << "line pixel joins the disc";
      }
      if (d > 3) {
        EXPECT_EQ(r.labels[s.index(x, y)], kNoRegion) << "background";
      }
    }
}

TEST(AutoShadeRegions, LineStrengthAutoReadsAlphaOrDarkOnLight) {
  Image on_alpha = paint(4, 1, [](float x, float, float* p) {
    p[0] = p[1] = p[2] = 0;
    p[3] = x < 2 ? 1.0f : 0.0f;
  });
  Image on_white = paint(4, 1, [](float x, float, float* p) {
    p[0] = p[1] = p[2] = x < 2 ? 0.0f : 1.0f;
    p[3] = 1;
  });
  const auto a = line_strength(on_alpha.cview(), LinesFrom::Auto);
  const auto w = line_strength(on_white.cview(), LinesFrom::Auto);
  EXPECT_EQ(a, (std::vector<float>{1, 1, 0, 0}));
  EXPECT_EQ(w, (std::vector<float>{1, 1, 0, 0}));
  EXPECT_EQ(line_strength(on_white.cview(), LinesFrom::Alpha), (std::vector<float>{1, 1, 1, 1}));
}

TEST(AutoShadeRegions, ColourRegionsMeetingWithoutALineAreOneSurface) {
  // Two flats split at x = 32; a line along the split over `drawn` of its
  // 48 rows. Without the line, or with a short one, the halves are one
  // surface; a line along most of the split (a small gap left) keeps two.
  const float a[3] = {0.9f, 0.6f, 0.5f}, b[3] = {0.2f, 0.3f, 0.8f};
  const Image flats = paint(64, 48, [&](float x, float, float* p) {
    for (int c = 0; c < 3; ++c) p[c] = x < 32 ? a[c] : b[c];
    p[3] = 1;
  });
  auto surfaces = [&](int drawn) {
    std::vector<uint8_t> line(64 * 48, 0);
    const GridShape s{64, 48};
    for (int y = 0; y < drawn; ++y)
      for (int x = 31; x <= 32; ++x) line[s.index(x, y)] = 1;
    const Regions colour = find_regions(flats.cview(), line, 0.04f, 16, 0.5f);
    EXPECT_EQ(colour.count, 2);
    const Regions r = merge_unstroked_regions(colour, line);
    for (int32_t l : r.labels) EXPECT_NE(l, kNoRegion);
    return r.count;
  };
  EXPECT_EQ(surfaces(0), 1);
  EXPECT_EQ(surfaces(12), 1);  // a quarter drawn: the paint meets along the rest
  EXPECT_EQ(surfaces(46), 2);  // a 2-row gap does not join them
  EXPECT_EQ(surfaces(48), 2);
}
