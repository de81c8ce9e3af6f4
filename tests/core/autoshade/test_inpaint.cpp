// SPDX-License-Identifier: Apache-2.0
// Dense vectors (§4.1.32): eq. 4.1 against eq. 4.2 in the setting of
// Figs. 4-4/4-7 (a stroke inside a region whose boundary vectors are 0).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/autoshade/inpaint.h"
#include "core/autoshade/multigrid.h"
#include "core/autoshade/surface.h"

using namespace celfx::autoshade;

namespace {

// A square region, boundary ring with n* = 0, and a vertical interior
// stroke with n* = (1, 0) (perpendicular to it): Fig. 4-4's middle stroke.
InpaintProblem fig_4_4(int n) {
  InpaintProblem p;
  p.shape = GridShape{n, n};
  p.labels.assign(p.shape.size(), 0);
  p.weight.assign(p.shape.size(), 0.0f);
  p.n1.assign(p.shape.size(), 0.0f);
  p.n2.assign(p.shape.size(), 0.0f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const size_t i = p.shape.index(x, y);
      if (x == 0 || y == 0 || x == n - 1 || y == n - 1) p.weight[i] = 2;
      if (x == n / 2 && y > n / 4 && y < 3 * n / 4) {
        p.weight[i] = 2;
        p.n1[i] = 1;
      }
    }
  return p;
}

// Max |curl| (centred differences) over pixels at least 2 from the edge of
// the grid and of the region.
double max_curl(const InpaintProblem& p, const InpaintResult& r) {
  const GridShape s = p.shape;
  double worst = 0;
  for (int y = 2; y + 2 < s.height; ++y)
    for (int x = 2; x + 2 < s.width; ++x) {
      bool inside = true;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) inside = inside && p.labels[s.index(x + dx, y + dy)] == 0;
      if (!inside) continue;
      const double c = 0.5 * (r.n2[s.index(x + 1, y)] - r.n2[s.index(x - 1, y)]) -
                       0.5 * (r.n1[s.index(x, y + 1)] - r.n1[s.index(x, y - 1)]);
      worst = std::max(worst, std::abs(c));
    }
  return worst;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

TEST(AutoShadeInpaint, Eq41IsNotCurlFreeWhereEq42Is) {
  const InpaintProblem p = fig_4_4(64);
  InpaintOptions opt;
  InpaintResult h1, df;
  ASSERT_TRUE(inpaint_h1(h1, p, opt, 2));
  ASSERT_TRUE(inpaint_divergence_free(df, p, opt, 2));
  const double c41 = max_curl(p, h1), c42 = max_curl(p, df);
  const double m41 = max_abs(h1.n1), m42 = max_abs(df.n1);
  // Both fields are of comparable size; eq. 4.1's turns (the harmonic bump
  // of n1 around the stroke's ends), eq. 4.2's is a gradient.
  EXPECT_GT(m41, 0.3);
  EXPECT_GT(m42, 0.3);
  EXPECT_GT(c41, 0.02 * m41);
  EXPECT_LT(c42, 1e-9 * m42 + 1e-12);
  // eq. 4.1 is the unconstrained minimum of the same energy.
  EXPECT_LE(h1.energy, df.energy * (1 + 1e-6));
}

TEST(AutoShadeInpaint, Eq42BeatsTheIntegratedEq41Field) {
  // Property over random problems: the eq. 4.2 field has no curl, an energy
  // at most 2% above that of the best gradient fit of eq. 4.1's field (a
  // curl-free competitor; in practice well below it), and never below
  // eq. 4.1's (the unconstrained minimum).
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 40 + 8 * trial;
    InpaintProblem p = fig_4_4(n);
    // Random blob region inside the square, random strokes of random vectors.
    const float cx = n * 0.5f, cy = n * 0.5f, a = 0.3f + 0.1f * u(rng);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const size_t i = p.shape.index(x, y);
        const float dx = (x - cx) / n, dy = (y - cy) / n, ang = std::atan2(dy, dx);
        const bool in = std::hypot(dx, dy) < a * (1 + 0.3f * std::sin(3 * ang + float(trial)));
        p.labels[i] = in ? 0 : kNoRegion;
        p.weight[i] = 0;
      }
    for (int s = 0; s < 3; ++s) {
      const float vx = u(rng), vy = u(rng);
      const int x0 = int(cx + u(rng) * n * 0.15f), y0 = int(cy + u(rng) * n * 0.15f);
      for (int k = -5; k <= 5; ++k) {
        const int x = x0 + (s == 1 ? 0 : k), y = y0 + (s == 1 ? k : (s == 2 ? k : 0));
        const size_t i = p.shape.index(x, y);
        if (p.labels[i] == kNoRegion) continue;
        p.weight[i] = 2;
        p.n1[i] = vx;
        p.n2[i] = vy;
      }
    }
    InpaintOptions opt;
    opt.max_outer = 60;
    InpaintResult h1, df;
    ASSERT_TRUE(inpaint_h1(h1, p, opt, 1));
    ASSERT_TRUE(inpaint_divergence_free(df, p, opt, 1));
    // The curl-free competitor: grad of the potential fitted to eq. 4.1's field.
    const Multigrid lap(region_laplacian(p.shape, p.labels));
    std::vector<double> phi, g1, g2;
    (void)fit_potential(phi, lap, p.labels, h1.n1, h1.n2, 1e-8, 200, 1);
    potential_gradient(g1, g2, p.shape, p.labels, phi, 1);
    const double e_fit = inpaint_energy(p, g1, g2);
    EXPECT_LE(h1.energy, df.energy * (1 + 1e-6)) << "trial " << trial;
    EXPECT_LE(df.energy, e_fit * 1.02) << "trial " << trial;
    EXPECT_LT(max_curl(p, df), 1e-9) << "trial " << trial;
  }
}

TEST(AutoShadeInpaint, DeterministicForAnyThreadCount) {
  const InpaintProblem p = fig_4_4(96);
  InpaintResult a, b;
  ASSERT_TRUE(inpaint_divergence_free(a, p, {}, 1));
  ASSERT_TRUE(inpaint_divergence_free(b, p, {}, 2));
  EXPECT_EQ(a.n1, b.n1);
  EXPECT_EQ(a.phi, b.phi);
}
