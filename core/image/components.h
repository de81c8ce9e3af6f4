// SPDX-License-Identifier: Apache-2.0
#pragma once
// Connected components of a grid of cells: the core's one flood fill
// (AutoShade's flat regions, the stroke graph's junction clusters and the
// hair locks it shades; HairInbetween's locks of a raster key).
//
// A grid is `width` x `height` cells, cell i = y * width + x, in index
// order (row 0 first: a caller whose order of reading is top row first on
// a y-up image numbers its rows from the top). A component is numbered by
// the index order of its first cell (its seed): 0, 1, ... It holds every
// cell reachable from the seed through neighbours (4: edge; 8: edge and
// corner) that are `member`s, not yet in a component, and `joins(seed, cell)`
// (a tolerance to the seed's colour, say). The cells of each component are
// visited breadth first from the seed; which cells it holds does not depend
// on that order. Single-threaded, no state: call it from as many threads as
// you like. Header-only so the predicates inline (they run once a cell).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace celfx {

enum class Connectivity { Four = 4, Eight = 8 };

/// Labels `label` (resized to width * height: each cell's component, or -1
/// for a cell in none) and returns the number of components. `member(i)`:
/// cell i may be in a component. `joins(seed, i)`: member cell i, next to
/// the component grown from cell `seed`, joins it. `visit(id, cells)`:
/// called once a component, in numbering order, with its cells (the seed
/// first; the vector is reused by the next component).
template <class Member, class Joins, class Visit>
int label_components(std::vector<int32_t>& label, int width, int height, Connectivity connectivity,
                     Member&& member, Joins&& joins, Visit&& visit) {
  const size_t w = size_t(width > 0 ? width : 0), n = w * size_t(height > 0 ? height : 0);
  label.assign(n, -1);
  // The 4 edge neighbours first, then the 4 corners.
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1}, kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  const int neighbours = connectivity == Connectivity::Eight ? 8 : 4;
  std::vector<size_t> cells;
  int count = 0;
  for (size_t seed = 0; seed < n; ++seed) {
    if (label[seed] >= 0 || !member(seed)) continue;
    const int32_t id = count++;
    cells.assign(1, seed);
    label[seed] = id;
    for (size_t head = 0; head < cells.size(); ++head) {
      const size_t i = cells[head];
      const int x = int(i % w), y = int(i / w);
      for (int k = 0; k < neighbours; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const size_t j = size_t(ny) * w + size_t(nx);
        if (label[j] >= 0 || !member(j) || !joins(seed, j)) continue;
        label[j] = id;
        cells.push_back(j);
      }
    }
    visit(id, cells);
  }
  return count;
}

/// The same with every neighbouring member joining.
template <class Member, class Visit>
int label_components(std::vector<int32_t>& label, int width, int height, Connectivity connectivity,
                     Member&& member, Visit&& visit) {
  return label_components(label, width, height, connectivity, member, [](size_t, size_t) { return true; }, visit);
}

}  // namespace celfx
