// SPDX-License-Identifier: Apache-2.0
// Surface estimation end to end on a disc (§4.1.3): outward vectors, a
// curl-free field, a dome.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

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

TEST(AutoShadeSurface, DiscIsADomeWithOutwardVectors) {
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

TEST(AutoShadeSurface, BadInputsAreErrorsThatNameTheInput) {
  Disc d;
  AutoShadeGeometry g;
  const AutoShadeGeometryParams p;
  // Different sizes.
  const Image small(Roi(0, 0, 10, 10), 4);
  Status st = estimate_surface(g, d.flats.cview(), small.cview(), {}, p, 1);
  EXPECT_EQ(st.code(), StatusCode::BadInput);
  EXPECT_NE(st.message().find("lines"), std::string::npos) << st.message();
  // NaN in an input.
  Image lines = image_copy(d.lines.cview());
  lines.pixel(3, 4)[3] = NAN;
  st = estimate_surface(g, d.flats.cview(), lines.cview(), {}, p, 1);
  EXPECT_EQ(st.code(), StatusCode::BadInput);
  EXPECT_NE(st.message().find("lines"), std::string::npos) << st.message();
  Image guides(d.flats.bounds(), 4);
  guides.pixel(1, 1)[0] = INFINITY;
  AutoShadeOptionalInputs opt;
  opt.guides = guides.cview();
  st = estimate_surface(g, d.flats.cview(), d.lines.cview(), opt, p, 1);
  EXPECT_NE(st.message().find("guides"), std::string::npos) << st.message();
  // Too few channels, bad parameters.
  const Image grey(d.flats.bounds(), 1);
  EXPECT_EQ(estimate_surface(g, grey.cview(), d.lines.cview(), {}, p, 1).code(), StatusCode::BadInput);
  AutoShadeGeometryParams bad = p;
  bad.tjunction_damping = 2;
  st = estimate_surface(g, d.flats.cview(), d.lines.cview(), {}, bad, 1);
  EXPECT_EQ(st.code(), StatusCode::BadParam);
  EXPECT_NE(st.message().find("tjunction_damping"), std::string::npos);
}

TEST(AutoShadeSurface, DegenerateInputsHaveDefinedResults) {
  const AutoShadeGeometryParams p;
  AutoShadeGeometry g;
  // No region at all: flat normals, zero height.
  const Image empty(Roi(0, 0, 32, 24), 4);
  ASSERT_TRUE(estimate_surface(g, empty.cview(), empty.cview(), {}, p, 1));
  EXPECT_EQ(g.stats.regions, 0);
  EXPECT_EQ(g.normals.pixel(5, 5)[2], 1.0f);
  EXPECT_EQ(g.height.pixel(5, 5)[0], 0.0f);
  // Empty line art: the disc's silhouette still sets the boundary vectors.
  Disc d;
  ASSERT_TRUE(estimate_surface(g, d.flats.cview(), empty.cview().cropped(Roi()), {}, p, 1).code() ==
              StatusCode::BadInput);
  const Image no_lines(d.flats.bounds(), 4);
  ASSERT_TRUE(estimate_surface(g, d.flats.cview(), no_lines.cview(), {}, p, 1));
  EXPECT_EQ(g.stats.strokes, 0);
  EXPECT_GT(g.height.pixel(int(Disc::kCx), int(Disc::kCy))[0], g.height.pixel(int(Disc::kCx + 25), int(Disc::kCy))[0]);
  // A region touching the frame border (all opaque: one region, no boundary
  // vectors on the border), and a stripe one pixel wide across it.
  const Image full = paint(40, 30, [](float x, float, float* px) {
    const bool stripe = int(x) == 20;
    px[0] = stripe ? 0.1f : 0.8f, px[1] = 0.5f, px[2] = 0.5f, px[3] = 1;
  });
  const Image lines40(full.bounds(), 4);
  ASSERT_TRUE(estimate_surface(g, full.cview(), lines40.cview(), {}, p, 1));
  EXPECT_EQ(g.stats.colour_regions, 2) << "the stripe is no region; its pixels join a side";
  EXPECT_EQ(g.stats.regions, 1) << "Surfaces::Lines: no line between the two colours, one surface";
  AutoShadeGeometryParams by_colour = p;
  by_colour.surfaces = Surfaces::ColourRegions;
  AutoShadeGeometry gc;
  ASSERT_TRUE(estimate_surface(gc, full.cview(), lines40.cview(), {}, by_colour, 1));
  EXPECT_EQ(gc.stats.regions, 2);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const float* n = g.normals.pixel(x, y);
      ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]));
      ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f);
    }
}

TEST(AutoShadeSurface, Eq41AndEq42AndThreadCounts) {
  Disc d;
  AutoShadeGeometryParams p;
  AutoShadeGeometry a, b, c;
  ASSERT_TRUE(estimate_surface(a, d.flats.cview(), d.lines.cview(), {}, p, 1));
  ASSERT_TRUE(estimate_surface(b, d.flats.cview(), d.lines.cview(), {}, p, 2));
  EXPECT_EQ(0, std::memcmp(a.normals.data(), b.normals.data(), a.normals.npixels_bytes())) << "identical bits";
  EXPECT_EQ(0, std::memcmp(a.height.data(), b.height.data(), a.height.npixels_bytes()));
  p.model = InpaintModel::H1;
  ASSERT_TRUE(estimate_surface(c, d.flats.cview(), d.lines.cview(), {}, p, 2));
  EXPECT_LE(c.stats.energy, a.stats.energy * (1 + 1e-6)) << "eq. 4.1 is the unconstrained minimum";
  // On a disc both models give nearly the same dome.
  const int x = int(Disc::kCx + 20), y = int(Disc::kCy);
  EXPECT_NEAR(c.normals.pixel(x, y)[0], a.normals.pixel(x, y)[0], 0.1f);
  // Height scale tilts the normals.
  p.model = InpaintModel::DivergenceFree;
  p.height_scale = 3;
  ASSERT_TRUE(estimate_surface(b, d.flats.cview(), d.lines.cview(), {}, p, 2));
  EXPECT_GT(b.normals.pixel(x, y)[0], a.normals.pixel(x, y)[0]);
  EXPECT_NEAR(b.height.pixel(int(Disc::kCx), int(Disc::kCy))[0], 3 * a.height.pixel(int(Disc::kCx), int(Disc::kCy))[0],
              1e-3f);
}

TEST(AutoShadeSurface, HairLockSkeletonAddsTangentVectors) {
  // One hair region (a tall ellipse of flats), its matte a lock: the
  // skeleton runs down the lock and adds vectors along it (§4.1.5).
  const Image flats = paint(64, 96, [](float x, float y, float* p) {
    const bool in = std::hypot((x - 32) / 20, (y - 48) / 40) <= 1;
    p[0] = in ? 0.9f : 0, p[1] = in ? 0.8f : 0, p[2] = in ? 0.3f : 0, p[3] = in ? 1.0f : 0.0f;
  });
  const Image lines(flats.bounds(), 4);
  const Image hair = paint(64, 96, [](float x, float y, float* p) {
    // A lock thicker at the top (root) than at the bottom (tip).
    const float half = 2 + 6 * (y - 14) / 70;
    p[0] = p[1] = p[2] = 0;
    p[3] = (y > 14 && y < 84 && std::abs(x - 32) < half) ? 1.0f : 0.0f;
  });
  AutoShadeGeometryParams p;
  AutoShadeGeometry with, without;
  AutoShadeOptionalInputs opt;
  opt.hair = hair.cview();
  ASSERT_TRUE(estimate_surface(without, flats.cview(), lines.cview(), {}, p, 1));
  ASSERT_TRUE(estimate_surface(with, flats.cview(), lines.cview(), opt, p, 1));
  EXPECT_EQ(with.stats.hair_locks, 1);
  EXPECT_GT(with.stats.constrained_pixels, without.stats.constrained_pixels + 30);
  // Along the skeleton the field follows the lock (vertical), root to tip.
  const float* f = with.field.pixel(32, 50);
  EXPECT_GT(std::abs(f[1]), 2 * std::abs(f[0]));
  EXPECT_GT(std::abs(f[1]), std::abs(without.field.pixel(32, 50)[1]) + 0.2f);
}

TEST(AutoShadeSurface, RegionsSolvedApartGiveTheSameBitsOnAnyThreadCount) {
  // Regions of very different sizes (a large disc, a small disc, a slab), so
  // that the schedule differs with the thread count: on 2 threads the large
  // disc costs over half and runs first on both, its rows split between
  // them (it has more pixels than threads_for's threshold, grid.h); on 3 and
  // 4 the regions run side by side, one per thread.
  const int w = 300, h = 230;
  const float big[3] = {0.9f, 0.7f, 0.6f}, small[3] = {0.3f, 0.5f, 0.9f}, slab[3] = {0.8f, 0.8f, 0.3f};
  auto in_big = [](float x, float y) { return std::hypot(x - 110, y - 115) <= 105; };
  auto in_small = [](float x, float y) { return std::hypot(x - 260, y - 170) <= 25; };
  auto in_slab = [](float x, float y) { return x >= 225 && x <= 290 && y >= 20 && y <= 80; };
  const Image flats = paint(w, h, [&](float x, float y, float* p) {
    const float* c = in_big(x, y) ? big : in_small(x, y) ? small : in_slab(x, y) ? slab : nullptr;
    for (int k = 0; k < 3; ++k) p[k] = c ? c[k] : 0.0f;
    p[3] = c ? 1.0f : 0.0f;
  });
  const Image lines = line_art(w, h, 1.5f, [](float x, float y) {
    const float slab_d = std::max(std::max(225 - x, x - 290), std::max(20 - y, y - 80));
    return std::min({std::abs(circle_distance(x, y, 110, 115, 105)), std::abs(circle_distance(x, y, 260, 170, 25)),
                     std::abs(slab_d)});
  });
  AutoShadeGeometryParams p;
  AutoShadeGeometry one;
  ASSERT_TRUE(estimate_surface(one, flats.cview(), lines.cview(), {}, p, 1));
  ASSERT_EQ(one.stats.regions, 3);
  for (int threads : {2, 3, 4}) {
    AutoShadeGeometry g;
    ASSERT_TRUE(estimate_surface(g, flats.cview(), lines.cview(), {}, p, threads));
    EXPECT_EQ(0, std::memcmp(one.normals.data(), g.normals.data(), one.normals.npixels_bytes())) << threads;
    EXPECT_EQ(0, std::memcmp(one.height.data(), g.height.data(), one.height.npixels_bytes())) << threads;
    EXPECT_EQ(0, std::memcmp(one.field.data(), g.field.data(), one.field.npixels_bytes())) << threads;
    EXPECT_EQ(one.stats.energy, g.stats.energy) << threads;
    EXPECT_EQ(one.stats.linear_iterations, g.stats.linear_iterations) << threads;
  }
  // Each region is a dome of its own: every region has a height above 0.
  EXPECT_GT(one.height.pixel(110, 115)[0], 1.0f);
  EXPECT_GT(one.height.pixel(260, 170)[0], 0.5f);
  EXPECT_GT(one.height.pixel(257, 50)[0], 0.5f);
}

TEST(AutoShadeSurface, AWholePixelMoveMovesTheSurfaceUnchanged) {
  // Issue 18 part 3: a drawing moved by whole pixels gives the same
  // surface, moved. A two-tone disc (one surface with Surfaces::Lines) and
  // a second outlined disc beside it, at (0, 0) and moved by (7, 4).
  const float a[3] = {0.9f, 0.6f, 0.5f}, b[3] = {0.3f, 0.5f, 0.9f};
  auto draw = [&](int ox, int oy, Image& flats, Image& lines) {
    flats = paint(96, 72, [&](float x, float y, float* p) {
      const float d1 = circle_distance(x, y, 30.0f + ox, 32.0f + oy, 20), d2 = circle_distance(x, y, 68.0f + ox, 36.0f + oy, 14);
      const bool in = d1 < 0 || d2 < 0;
      for (int c = 0; c < 3; ++c) p[c] = in ? (y < 32.0f + oy ? a[c] : b[c]) : 0.0f;
      p[3] = in ? 1.0f : 0.0f;
    });
    lines = line_art(96, 72, 1.0f, [&](float x, float y) {
      return std::min(std::abs(circle_distance(x, y, 30.0f + ox, 32.0f + oy, 20)),
                      std::abs(circle_distance(x, y, 68.0f + ox, 36.0f + oy, 14)));
    });
  };
  Image f0, l0, f1, l1;
  draw(0, 0, f0, l0);
  draw(7, 4, f1, l1);
  const AutoShadeGeometryParams p;
  AutoShadeGeometry g0, g1;
  ASSERT_TRUE(estimate_surface(g0, f0.cview(), l0.cview(), {}, p, 1));
  ASSERT_TRUE(estimate_surface(g1, f1.cview(), l1.cview(), {}, p, 2));
  EXPECT_EQ(g0.stats.regions, 2);
  int compared = 0;
  for (int y = 0; y + 4 < 72; ++y)
    for (int x = 0; x + 7 < 96; ++x) {
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(g0.normals.pixel(x, y)[c], g1.normals.pixel(x + 7, y + 4)[c]) << x << "," << y;
      ASSERT_EQ(g0.height.pixel(x, y)[0], g1.height.pixel(x + 7, y + 4)[0]);
      compared += g0.normals.pixel(x, y)[2] < 1.0f;
    }
  EXPECT_GT(compared, 1500);
}
