// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/distance_transform.h"

#include <cmath>
#include <limits>

namespace celfx::skeleton {

FeatureTransform euclidean_feature_transform(const std::vector<unsigned char>& seed, int width, int height) {
  FeatureTransform ft;
  ft.width = width;
  ft.height = height;
  const size_t n = size_t(width) * size_t(height);
  ft.distance.assign(n, std::numeric_limits<double>::infinity());
  ft.nearest.assign(n, -1);
  if (width <= 0 || height <= 0) return ft;
  auto at = [width](int i, int j) { return size_t(j) * size_t(width) + size_t(i); };

  // Pass 1, per column: the nearest seed row in the same column (two scans).
  std::vector<int> col_seed(n, -1);
  for (int i = 0; i < width; ++i) {
    int last = -1;
    for (int j = 0; j < height; ++j) {
      if (seed[at(i, j)]) last = j;
      col_seed[at(i, j)] = last;
    }
    last = -1;
    for (int j = height - 1; j >= 0; --j) {
      if (seed[at(i, j)]) last = j;
      const int below = col_seed[at(i, j)];
      // Keep the lower row on a tie (determinism: smallest row wins).
      if (last >= 0 && (below < 0 || (last - j) < (j - below))) col_seed[at(i, j)] = last;
    }
  }

  // Pass 2, per row: lower envelope of the parabolas (x - i)^2 + g(i)^2 over
  // the columns i that have a seed.
  std::vector<int> v(static_cast<size_t>(width));
  std::vector<double> z(static_cast<size_t>(width) + 1), g(static_cast<size_t>(width));
  for (int j = 0; j < height; ++j) {
    int k = -1;
    for (int i = 0; i < width; ++i) {
      const int s = col_seed[at(i, j)];
      if (s < 0) continue;
      g[size_t(i)] = double(s - j) * double(s - j);
      while (k >= 0) {
        const int q = v[size_t(k)];
        // Intersection of the parabolas of q and i.
        const double x = ((g[size_t(i)] + double(i) * i) - (g[size_t(q)] + double(q) * q)) / (2.0 * (i - q));
        if (x <= z[size_t(k)]) {
          --k;
        } else {
          break;
        }
      }
      ++k;
      v[size_t(k)] = i;
      z[size_t(k)] = k == 0 ? -std::numeric_limits<double>::infinity()
                            : ((g[size_t(i)] + double(i) * i) - (g[size_t(v[size_t(k - 1)])] +
                                                                 double(v[size_t(k - 1)]) * v[size_t(k - 1)])) /
                                  (2.0 * (i - v[size_t(k - 1)]));
      z[size_t(k) + 1] = std::numeric_limits<double>::infinity();
    }
    if (k < 0) continue;  // no seed anywhere in the grid's columns
    int m = 0;
    for (int x = 0; x < width; ++x) {
      while (z[size_t(m) + 1] < x) ++m;
      const int q = v[size_t(m)];
      const double d2 = double(x - q) * double(x - q) + g[size_t(q)];
      ft.distance[at(x, j)] = std::sqrt(d2);
      ft.nearest[at(x, j)] = int(at(q, col_seed[at(q, j)]));
    }
  }
  return ft;
}

}  // namespace celfx::skeleton
