// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/algo/parallel.h"

namespace celfx::autoshade {

namespace {

// potential_rhs of the field (m1(i), m2(i)); every element of b written.
template <typename M1, typename M2>
void rhs_of(std::vector<double>& b, GridShape s, const std::vector<int32_t>& labels, const M1& m1, const M2& m2,
            int nthreads) {
  b.resize(s.size());
  const size_t w = size_t(s.width);
  parallel_for(0, s.height, threads_for(s.size(), nthreads), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t i = s.index(x, y);
        const int32_t r = labels[i];
        double acc = 0;
        if (r != kNoRegion) {
          // In-links (west, south) add their value, out-links (east, north) subtract it.
          if (x > 0 && labels[i - 1] == r) acc += 0.5 * (m1(i - 1) + m1(i));
          if (x + 1 < s.width && labels[i + 1] == r) acc -= 0.5 * (m1(i) + m1(i + 1));
          if (y > 0 && labels[i - w] == r) acc += 0.5 * (m2(i - w) + m2(i));
          if (y + 1 < s.height && labels[i + w] == r) acc -= 0.5 * (m2(i) + m2(i + w));
        }
        b[i] = acc;
      }
  });
}

}  // namespace

void potential_rhs(std::vector<double>& b, GridShape s, const std::vector<int32_t>& labels,
                   const std::vector<double>& m1, const std::vector<double>& m2, int nthreads) {
  rhs_of(b, s, labels, [&](size_t i) { return m1[i]; }, [&](size_t i) { return m2[i]; }, nthreads);
}

void potential_rhs_sum(std::vector<double>& b, GridShape s, const std::vector<int32_t>& labels,
                       const std::vector<double>& n1, const std::vector<double>& u1, const std::vector<double>& n2,
                       const std::vector<double>& u2, int nthreads) {
  rhs_of(b, s, labels, [&](size_t i) { return n1[i] + u1[i]; }, [&](size_t i) { return n2[i] + u2[i]; }, nthreads);
}

void potential_gradient(std::vector<double>& p1, std::vector<double>& p2, GridShape s,
                        const std::vector<int32_t>& labels, const std::vector<double>& phi, int nthreads) {
  p1.resize(s.size());
  p2.resize(s.size());
  parallel_for(0, s.height, threads_for(s.size(), nthreads), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t i = s.index(x, y);
        if (labels[i] == kNoRegion)
          p1[i] = p2[i] = 0.0;
        else
          gradient_at(p1[i], p2[i], s, labels, phi, x, y, i);
      }
  });
}

SolveReport fit_potential(std::vector<double>& phi, const Multigrid& laplacian, const std::vector<int32_t>& labels,
                          const std::vector<double>& m1, const std::vector<double>& m2, double tolerance,
                          int max_iterations, int nthreads, const std::function<bool()>& aborted) {
  const GridShape s = laplacian.fine().shape;
  std::vector<double> b;
  potential_rhs(b, s, labels, m1, m2, nthreads);
  return laplacian.solve(phi, b, tolerance, max_iterations, nthreads, aborted);
}

void surface_from_potential(std::vector<float>& height, std::vector<float>& normals, GridShape s,
                            const std::vector<int32_t>& labels, int nregions, const std::vector<double>& phi,
                            float height_scale, int nthreads) {
  height.assign(s.size(), 0.0f);
  normals.assign(s.size() * 3, 0.0f);
  std::vector<double> highest(size_t(std::max(nregions, 0)), -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < s.size(); ++i)
    if (labels[i] != kNoRegion) highest[size_t(labels[i])] = std::max(highest[size_t(labels[i])], phi[i]);
  std::vector<double> p1, p2;
  potential_gradient(p1, p2, s, labels, phi, nthreads);
  parallel_for(0, s.height, threads_for(s.size(), nthreads), [&](int y0, int y1) {
    for (size_t i = s.index(0, y0), e = s.index(0, y1); i < e; ++i) {
      float* n = &normals[3 * i];
      if (labels[i] == kNoRegion) {
        n[2] = 1.0f;
        continue;
      }
      // height = -phi: the lowest height is at the highest phi.
      height[i] = float((highest[size_t(labels[i])] - phi[i]) * double(height_scale));
      const double nx = double(height_scale) * p1[i], ny = double(height_scale) * p2[i];
      const double inv = 1.0 / std::sqrt(nx * nx + ny * ny + 1.0);
      n[0] = float(nx * inv);
      n[1] = float(ny * inv);
      n[2] = float(inv);
    }
  });
}

}  // namespace celfx::autoshade
