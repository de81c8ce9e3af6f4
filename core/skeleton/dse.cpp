// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/dse.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/skeleton/skeleton_graph.h"

namespace celfx::skeleton {

namespace {

// Calls f(cell) for every shape cell within radius[c] of the centre of c.
template <typename F>
void for_disk(const MaskGrid& shape, int c, double r, F&& f) {
  const int w = shape.width;
  const int ci = c % w, cj = c / w;
  const int ir = int(std::floor(r));
  const double r2 = r * r;
  for (int dj = -ir; dj <= ir; ++dj) {
    const int j = cj + dj;
    if (j < 0 || j >= shape.height) continue;
    for (int di = -ir; di <= ir; ++di) {
      const int i = ci + di;
      if (i < 0 || i >= w || double(di) * di + double(dj) * dj > r2) continue;
      const size_t k = size_t(j) * size_t(w) + size_t(i);
      if (shape.inside[k]) f(k);
    }
  }
}

}  // namespace

double reconstruction_area(const CellSet& cells, const MaskGrid& shape, const std::vector<double>& radius) {
  std::vector<unsigned char> covered(cells.size(), 0);
  double area = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!cells[c]) continue;
    for_disk(shape, int(c), radius[c], [&](size_t k) {
      if (!covered[k]) {
        covered[k] = 1;
        area += 1;
      }
    });
  }
  return area;
}

void discrete_skeleton_evolution(CellSet& cells, const MaskGrid& shape, const std::vector<double>& radius,
                                 const DseParams& params, DseReport* report) {
  const int w = shape.width, h = shape.height;
  // How many skeleton disks cover each cell: a branch's loss is the cells
  // covered by its own disks only.
  std::vector<int> coverage(cells.size(), 0);
  double area = 0;
  for (size_t c = 0; c < cells.size(); ++c)
    if (cells[c])
      for_disk(shape, int(c), radius[c], [&](size_t k) { area += coverage[k]++ == 0 ? 1 : 0; });
  if (report) report->area_before = area;

  std::vector<int> local(cells.size(), 0);
  std::vector<size_t> touched;
  while (area > 0) {
    std::vector<int> ends;
    for (size_t c = 0; c < cells.size(); ++c)
      if (cells[c] && skeleton_neighbours(cells, w, h, int(c)).size() == 1) ends.push_back(int(c));
    if (int(ends.size()) <= params.min_ends) break;

    double best_loss = std::numeric_limits<double>::infinity();
    std::vector<int> best_branch;
    for (int e : ends) {
      bool junction = false;
      std::vector<int> branch = end_branch(cells, w, h, e, &junction);
      if (!junction || branch.empty()) continue;
      touched.clear();
      for (int c : branch)
        for_disk(shape, c, radius[size_t(c)], [&](size_t k) {
          if (local[k]++ == 0) touched.push_back(k);
        });
      double loss = 0;
      for (size_t k : touched) {
        loss += local[k] == coverage[k] ? 1 : 0;
        local[k] = 0;
      }
      if (loss < best_loss) {
        best_loss = loss;
        best_branch = std::move(branch);
      }
    }
    if (best_branch.empty()) break;
    const double relevance = (area - best_loss) / area;  // w_i, eq. 3-12
    if (1.0 - relevance > params.max_area_loss) break;
    for (int c : best_branch) {
      cells[size_t(c)] = 0;
      for_disk(shape, c, radius[size_t(c)], [&](size_t k) { area -= --coverage[k] == 0 ? 1 : 0; });
    }
    if (report) report->removed_relevance.push_back(relevance);
  }
  if (report) report->area_after = area;
}

}  // namespace celfx::skeleton
