// SPDX-License-Identifier: Apache-2.0
// Discrete Curve Evolution (eq. 3-10): the relevance by hand, removal in
// relevance order over many random polygons, corners kept, and the
// arc-length tools of polyline.h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/skeleton/dce.h"
#include "core/skeleton/polyline.h"

using namespace celfx::skeleton;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// A right angle with sides 3 and 4 of a curve of total length 10:
// K = (pi/2) * 0.3 * 0.4 / 0.7.
TEST(Dce, RelevanceByHand) {
  const double k = dce_relevance(Vec2(0, 0), Vec2(3, 0), Vec2(3, 4), 10.0);
  EXPECT_NEAR(k, (kPi / 2) * 0.3 * 0.4 / 0.7, 1e-12);
  // Straight on: no relevance; turning back: beta = pi.
  EXPECT_NEAR(dce_relevance(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), 1.0), 0.0, 1e-15);
  EXPECT_NEAR(dce_relevance(Vec2(0, 0), Vec2(1, 0), Vec2(0, 0), 2.0), kPi * 0.25, 1e-12);
}

// Replaying the removals: each removed vertex had the smallest relevance of
// the polygon at that step (lowest K first), on 50 random polygons.
TEST(Dce, RemovesLowestRelevanceFirst) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(5.0, 20.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 8 + trial % 25;
    Polyline poly;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * k / n, r = radius(rng);
      poly.push_back(Vec2(r * std::cos(a), r * std::sin(a)));
    }
    const bool closed = trial % 2 == 0;
    DceParams p;
    p.min_vertices = 3;
    const DceResult res = discrete_curve_evolution(poly, closed, p);
    ASSERT_EQ(res.kept.size() + res.removal_order.size(), size_t(n));
    double scale = polyline_length(poly) + (closed ? (poly.front() - poly.back()).norm() : 0.0);
    std::vector<int> alive(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) alive[size_t(i)] = i;
    for (size_t step = 0; step < res.removal_order.size(); ++step) {
      const int m = int(alive.size());
      double kmin = 1e300;
      double kremoved = -1;
      for (int a = 0; a < m; ++a) {
        if (!closed && (a == 0 || a == m - 1)) continue;
        const Vec2& u = poly[size_t(alive[size_t((a + m - 1) % m)])];
        const Vec2& v = poly[size_t(alive[size_t(a)])];
        const Vec2& w = poly[size_t(alive[size_t((a + 1) % m)])];
        const double k = dce_relevance(u, v, w, scale);
        kmin = std::min(kmin, k);
        if (alive[size_t(a)] == res.removal_order[step]) kremoved = k;
      }
      ASSERT_GE(kremoved, 0) << "trial " << trial << " step " << step;
      EXPECT_NEAR(kremoved, kmin, 1e-12) << "trial " << trial << " step " << step;
      EXPECT_NEAR(res.removal_relevance[step], kremoved, 1e-12);
      alive.erase(std::find(alive.begin(), alive.end(), res.removal_order[step]));
    }
    if (!closed) {
      EXPECT_EQ(res.kept.front(), 0);
      EXPECT_EQ(res.kept.back(), n - 1);
    }
  }
}

// A square outline sampled densely, with a small dent: DCE to four vertices
// keeps the four corners; with the convexity rule it stops at the corners
// as soon as the dent is gone.
TEST(Dce, KeepsCornersOfDentedSquare) {
  Polyline poly;
  for (int i = 0; i < 40; ++i) poly.push_back(Vec2(i, 0));
  for (int i = 0; i < 40; ++i) poly.push_back(Vec2(40, i));
  for (int i = 40; i > 0; --i) poly.push_back(Vec2(i, i == 20 ? 39.0 : 40.0));  // dent at (20, 39)
  for (int i = 40; i > 0; --i) poly.push_back(Vec2(0, i));
  for (bool convex : {false, true}) {
    DceParams p;
    p.min_vertices = 4;
    p.stop_when_convex = convex;
    const DceResult res = discrete_curve_evolution(poly, true, p);
    ASSERT_EQ(res.kept.size(), 4u) << "convex rule " << convex;
    for (int k : res.kept) {
      const Vec2& v = poly[size_t(k)];
      EXPECT_TRUE((v.x() == 0 || v.x() == 40) && (v.y() == 0 || v.y() == 40)) << v.transpose();
    }
  }
}

// Collinear points: ties broken towards even spacing.
TEST(Dce, StraightLineKeepsEvenSpacing) {
  Polyline line;
  for (int i = 0; i <= 64; ++i) line.push_back(Vec2(i, 0));
  DceParams p;
  p.min_vertices = 5;
  const DceResult res = discrete_curve_evolution(line, false, p);
  ASSERT_EQ(res.kept.size(), 5u);
  for (size_t k = 1; k < res.kept.size(); ++k) EXPECT_NEAR(res.kept[k] - res.kept[k - 1], 16, 4);
}

TEST(Polyline, ResampleAtFractions) {
  const Polyline p{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)};
  EXPECT_DOUBLE_EQ(polyline_length(p), 20.0);
  const std::vector<double> f = arclength_fractions(p);
  EXPECT_DOUBLE_EQ(f[1], 0.5);
  const Polyline q = resample_at_fractions(p, {0.0, 0.25, 0.75, 1.0, 2.0});
  EXPECT_TRUE(q[0].isApprox(Vec2(0, 0)));
  EXPECT_TRUE(q[1].isApprox(Vec2(5, 0)));
  EXPECT_TRUE(q[2].isApprox(Vec2(10, 5)));
  EXPECT_TRUE(q[3].isApprox(Vec2(10, 10)));
  EXPECT_TRUE(q[4].isApprox(Vec2(10, 10)));
}
