// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/skeleton_growing.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace celfx::skeleton {

namespace {

// The generating points must be this many cells apart at least, and this
// fraction of the local radius: pixel noise on a straight side moves the
// nearest point by about one cell.
constexpr double kMinFeatureGap = 2.0;
constexpr double kFeatureGapPerRadius = 0.5;

}  // namespace

void thin_cells(CellSet& cells, int width, int height) {
  auto get = [&](int i, int j) -> int {
    return (i >= 0 && j >= 0 && i < width && j < height) ? (cells[size_t(j) * size_t(width) + size_t(i)] ? 1 : 0)
                                                         : 0;
  };
  std::vector<size_t> to_clear;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      to_clear.clear();
      for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
          if (!get(i, j)) continue;
          // Neighbours P2..P9 clockwise from north (y up: north is j + 1).
          const int p[8] = {get(i, j + 1), get(i + 1, j + 1), get(i + 1, j), get(i + 1, j - 1),
                            get(i, j - 1), get(i - 1, j - 1), get(i - 1, j), get(i - 1, j + 1)};
          int b = 0, a = 0;
          for (int k = 0; k < 8; ++k) {
            b += p[k];
            a += (p[k] == 0 && p[(k + 1) % 8] == 1) ? 1 : 0;
          }
          if (b < 2 || b > 6 || a != 1) continue;
          const bool c1 = pass == 0 ? (p[0] * p[2] * p[4] == 0) : (p[0] * p[2] * p[6] == 0);
          const bool c2 = pass == 0 ? (p[2] * p[4] * p[6] == 0) : (p[0] * p[4] * p[6] == 0);
          if (c1 && c2) to_clear.push_back(size_t(j) * size_t(width) + size_t(i));
        }
      }
      for (size_t c : to_clear) cells[c] = 0;
      changed = changed || !to_clear.empty();
    }
  }
}

CellSet grow_skeleton(const GrowingInput& in) {
  const MaskGrid& g = *in.shape;
  const FeatureTransform& ft = *in.transform;
  const std::vector<int>& seg = *in.segment_of_cell;
  const int w = g.width, h = g.height;
  auto idx = [w](int i, int j) { return size_t(j) * size_t(w) + size_t(i); };
  CellSet ridge(size_t(w) * size_t(h), 0);

  auto feature_pos = [w](int c) { return Vec2(c % w, c / w); };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (!g.at(i, j) || !(ft.distance[idx(i, j)] > 0)) continue;
      const int fc = ft.nearest[idx(i, j)];
      if (fc < 0) continue;
      // Right and up neighbours: each pair is looked at once.
      const int nb[2][2] = {{i + 1, j}, {i, j + 1}};
      for (const auto& q : nb) {
        if (!g.at(q[0], q[1]) || !(ft.distance[idx(q[0], q[1])] > 0)) continue;
        const int fq = ft.nearest[idx(q[0], q[1])];
        if (fq < 0 || seg[size_t(fc)] == seg[size_t(fq)]) continue;
        const double r = std::max(ft.distance[idx(i, j)], ft.distance[idx(q[0], q[1])]);
        const double gap = (feature_pos(fc) - feature_pos(fq)).norm();
        if (gap < std::max(kMinFeatureGap, kFeatureGapPerRadius * r)) continue;
        ridge[idx(i, j)] = 1;
        ridge[idx(q[0], q[1])] = 1;
      }
    }
  }
  thin_cells(ridge, w, h);

  // Seed: the EDT maximum (first in scan order on ties), or the ridge cell
  // nearest to it when the maximum itself is not a ridge cell.
  size_t best = 0;
  double best_d = -1;
  for (size_t c = 0; c < ridge.size(); ++c)
    if (g.inside[c] && ft.distance[c] > best_d) {
      best_d = ft.distance[c];
      best = c;
    }
  CellSet out(ridge.size(), 0);
  if (best_d < 0) return out;
  if (!ridge[best]) {
    const Vec2 m(double(best % size_t(w)), double(best / size_t(w)));
    double dmin = std::numeric_limits<double>::infinity();
    size_t pick = ridge.size();
    for (size_t c = 0; c < ridge.size(); ++c) {
      if (!ridge[c]) continue;
      const double d = (Vec2(double(c % size_t(w)), double(c / size_t(w))) - m).squaredNorm();
      if (d < dmin) {
        dmin = d;
        pick = c;
      }
    }
    if (pick == ridge.size()) return out;
    best = pick;
  }
  // Grow: the 8-connected ridge component of the seed.
  std::deque<size_t> todo{best};
  out[best] = 1;
  while (!todo.empty()) {
    const size_t c = todo.front();
    todo.pop_front();
    const int ci = int(c % size_t(w)), cj = int(c / size_t(w));
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ni = ci + di, nj = cj + dj;
        if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        const size_t nc = idx(ni, nj);
        if (ridge[nc] && !out[nc]) {
          out[nc] = 1;
          todo.push_back(nc);
        }
      }
  }
  return out;
}

}  // namespace celfx::skeleton
