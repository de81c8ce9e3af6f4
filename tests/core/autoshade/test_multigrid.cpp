// SPDX-License-Identifier: Apache-2.0
// Multigrid (core/autoshade/multigrid.h) against analytic Poisson solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/autoshade/multigrid.h"

using namespace celfx::autoshade;

namespace {

constexpr double kPi = 3.14159265358979323846;

// -Laplace u = f on the unit square, u = cos(pi x) cos(pi y): Neumann data 0,
// f = 2 pi^2 u. Cell-centred grid of n x n, h = 1/n; the discrete system is
// h^2 f = A u with A the unit-link Neumann Laplacian (singular, mean free).
double poisson_error(int n, int* iterations) {
  const GridShape s{n, n};
  std::vector<int32_t> labels(s.size(), 0);
  Multigrid mg(region_laplacian(s, labels));
  std::vector<double> f(s.size()), exact(s.size());
  const double h = 1.0 / n;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double u = std::cos(kPi * (x + 0.5) * h) * std::cos(kPi * (y + 0.5) * h);
      exact[s.index(x, y)] = u;
      f[s.index(x, y)] = 2 * kPi * kPi * u * h * h;
    }
  std::vector<double> u;
  const SolveReport rep = mg.solve(u, f, 1e-8, 100, 2);
  EXPECT_TRUE(rep.converged) << n << ": " << rep.relative_residual;
  *iterations = rep.iterations;
  std::printf("n=%d it=%d res=%g\n", n, rep.iterations, rep.relative_residual);
  double mean = 0;
  for (float v : u) mean += v;
  mean /= double(s.size());
  double err = 0;
  for (size_t i = 0; i < s.size(); ++i) err = std::max(err, std::abs(u[i] - mean - exact[i]));
  return err;
}

}  // namespace

TEST(AutoShadeMultigrid, PoissonConvergesAtSecondOrderInFewIterations) {
  int it32 = 0, it64 = 0, it128 = 0;
  const double e32 = poisson_error(32, &it32), e64 = poisson_error(64, &it64), e128 = poisson_error(128, &it128);
  // Second-order discretisation: the error falls ~4x per halving of h.
  EXPECT_GT(e32 / e64, 3.5);
  EXPECT_GT(e64 / e128, 3.5);
  EXPECT_LT(e128, 2e-4);
  // MG-PCG: iteration count nearly independent of the grid.
  EXPECT_LE(it128, 14);
  EXPECT_LE(it128, it32 + 4);
}

TEST(AutoShadeMultigrid, VCycleContractsByAStatedFactor) {
  const GridShape s{96, 80};
  std::vector<int32_t> labels(s.size(), 0);
  LinkOperator op = region_laplacian(s, labels);
  for (float& a : op.shift) a = 1e-3f;  // SPD: plain V-cycles converge to the unique solution
  Multigrid mg(op);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> d(-1, 1);
  std::vector<double> f(s.size()), u;
  for (double& v : f) v = d(rng);
  const SolveReport one = mg.solve_vcycles(u, f, 0, 1, 1);
  u.clear();
  const SolveReport ten = mg.solve_vcycles(u, f, 0, 10, 1);
  const double rate = std::pow(ten.relative_residual / one.relative_residual, 1.0 / 9.0);
  EXPECT_LT(rate, 0.7) << "mean residual reduction per V-cycle";
}

TEST(AutoShadeMultigrid, MaskedRegionsAreIndependentAndThreadCountInvariant) {
  // Two regions side by side, with and without a cut between them: each
  // region's solution depends only on its own data.
  const GridShape s{64, 48};
  std::vector<int32_t> labels(s.size());
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) labels[s.index(x, y)] = (x < 20 + y / 4) ? 0 : 1;
  labels[s.index(5, 5)] = kNoRegion;
  LinkOperator op = region_laplacian(s, labels);
  std::vector<double> f(s.size(), 0.0);
  for (size_t i = 0; i < s.size(); ++i) {
    op.shift[i] = (i % 7 == 0) ? 0.5f : 0.0f;
    f[i] = labels[i] == 0 ? double(i % 5) : 0.0;
  }
  Multigrid mg(op);
  std::vector<double> u1, u2;
  ASSERT_TRUE(mg.solve(u1, f, 1e-8, 200, 1).converged);
  ASSERT_TRUE(mg.solve(u2, f, 1e-8, 200, 2).converged);
  EXPECT_EQ(u1, u2) << "bitwise identical for any thread count";
  for (size_t i = 0; i < s.size(); ++i)
    if (labels[i] != 0) {
      EXPECT_NEAR(u1[i], 0.0, 1e-6);
    }
}
