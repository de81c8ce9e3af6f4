// SPDX-License-Identifier: Apache-2.0
// core/image/components.h against a union-find written here from the
// definition (cells joined with their member neighbours), on seeded random
// grids, and on small grids whose components are known by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "core/image/components.h"

using namespace celfx;

namespace {

// Components by union-find over every member pair of neighbours, numbered
// by their first cell in index order: the definition, not the flood fill.
std::vector<int32_t> union_find_labels(const std::vector<uint8_t>& in, int w, int h, bool eight) {
  std::vector<size_t> parent(in.size());
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y * w + x);
      if (!in[i]) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h || !in[size_t(ny * w + nx)]) continue;
          parent[find(i)] = find(size_t(ny * w + nx));
        }
    }
  std::vector<int32_t> label(in.size(), -1), of_root(in.size(), -1);
  int32_t next = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    if (!in[i]) continue;
    const size_t r = find(i);
    if (of_root[r] < 0) of_root[r] = next++;
    label[i] = of_root[r];
  }
  return label;
}

}  // namespace

TEST(Components, AgreeWithUnionFindOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + int(rng() % 23), h = 1 + int(rng() % 17);
    const double density = 0.2 + 0.6 * double(rng() % 1000) / 1000.0;
    std::vector<uint8_t> in(size_t(w * h));
    for (uint8_t& c : in) c = double(rng() % 1000) / 1000.0 < density;
    for (bool eight : {false, true}) {
      std::vector<int32_t> label;
      std::vector<size_t> sizes;
      const int n = label_components(label, w, h, eight ? Connectivity::Eight : Connectivity::Four,
                                     [&](size_t i) { return in[i] != 0; },
                                     [&](int id, const std::vector<size_t>& cells) {
                                       EXPECT_EQ(size_t(id), sizes.size());
                                       EXPECT_EQ(label[cells.front()], id);
                                       sizes.push_back(cells.size());
                                     });
      const std::vector<int32_t> want = union_find_labels(in, w, h, eight);
      ASSERT_EQ(label, want) << w << "x" << h << " trial " << trial << (eight ? " 8" : " 4");
      ASSERT_EQ(size_t(n), sizes.size());
      for (int id = 0; id < n; ++id)
        EXPECT_EQ(sizes[size_t(id)], size_t(std::count(want.begin(), want.end(), id)));
    }
  }
}

TEST(Components, DiagonalCellsJoinOnlyWithEightNeighbours) {
  // 1 0
  // 0 1
  const std::vector<uint8_t> in = {1, 0, 0, 1};
  std::vector<int32_t> label;
  auto member = [&](size_t i) { return in[i] != 0; };
  auto none = [](int, const std::vector<size_t>&) {};
  EXPECT_EQ(label_components(label, 2, 2, Connectivity::Four, member, none), 2);
  EXPECT_EQ(label, (std::vector<int32_t>{0, -1, -1, 1}));
  EXPECT_EQ(label_components(label, 2, 2, Connectivity::Eight, member, none), 1);
  EXPECT_EQ(label, (std::vector<int32_t>{0, -1, -1, 0}));
}

TEST(Components, JoinsIsAskedAgainstTheSeed) {
  // A ramp 0, 1, 2, ..., 9 with a tolerance of 2 to the seed's value: each
  // component is three cells, though every step is only 1 (a tolerance to
  // the neighbour would make it one component).
  std::vector<int32_t> label;
  const int n = label_components(
      label, 10, 1, Connectivity::Four, [](size_t) { return true; },
      [](size_t seed, size_t i) { return i - seed <= 2; }, [](int, const std::vector<size_t>&) {});
  EXPECT_EQ(n, 4);
  EXPECT_EQ(label, (std::vector<int32_t>{0, 0, 0, 1, 1, 1, 2, 2, 2, 3}));
}

TEST(Components, EmptyGrid) {
  std::vector<int32_t> label(3, 5);
  EXPECT_EQ(label_components(label, 0, 4, Connectivity::Eight, [](size_t) { return true; },
                             [](int, const std::vector<size_t>&) {}),
            0);
  EXPECT_TRUE(label.empty());
}
