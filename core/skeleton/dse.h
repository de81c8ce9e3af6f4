// SPDX-License-Identifier: Apache-2.0
#pragma once
// Discrete Skeleton Evolution (Bai, Latecki & Liu 2007; thesis §3.2.21,
// eqs. 3-11 and 3-12): end branches are removed one at a time, the one of
// largest relevance
//
//   w_i = A(R(S - P_i)) / A(R(S)),   R(S) = union over s in S of B(s, r(s))
//
// first (the branch whose removal loses the least reconstructed area), while
// the loss 1 - w_i stays at or below a threshold. A is a count of cells, as
// in the thesis; the disks are clipped to the shape.

#include <vector>

#include "core/skeleton/mask_grid.h"
#include "core/skeleton/skeleton_growing.h"

namespace celfx::skeleton {

struct DseParams {
  /// Largest fraction of A(R(S)) one removal may lose (1 - w_i of eq. 3-12).
  double max_area_loss = 0.02;
  /// Never prune below this many end cells (2: a path is left alone).
  int min_ends = 2;
};

struct DseReport {
  std::vector<double> removed_relevance;  ///< w_i of each removed branch, in order
  double area_before = 0, area_after = 0;  ///< A(R(S)) in cells
};

/// A(R(S)) of eq. 3-11: the cells of `shape` within radius[c] of the centre
/// of some skeleton cell c (radius is per grid cell, row-major).
double reconstruction_area(const CellSet& cells, const MaskGrid& shape, const std::vector<double>& radius);

/// Prunes `cells` in place by DSE. Ties in w go to the end cell first in
/// scan order. `report` may be null.
void discrete_skeleton_evolution(CellSet& cells, const MaskGrid& shape, const std::vector<double>& radius,
                                 const DseParams& params, DseReport* report);

}  // namespace celfx::skeleton
