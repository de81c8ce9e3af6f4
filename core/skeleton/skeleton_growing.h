// SPDX-License-Identifier: Apache-2.0
#pragma once
// Skeleton growing (§3.2.21, after Bai, Latecki & Liu 2007): from the cell of
// largest EDT value, the skeleton grows over the EDT's ridges, keeping only
// points whose generating points (nearest contour cells) lie on at least two
// different segments of the DCE partition of the contour.

#include <array>
#include <vector>

#include "core/skeleton/distance_transform.h"
#include "core/skeleton/mask_grid.h"

namespace celfx::skeleton {

/// Cells of a grid that belong to a skeleton (row-major, 1 = skeleton).
using CellSet = std::vector<unsigned char>;

struct GrowingInput {
  const MaskGrid* shape = nullptr;  ///< the filled shape
  /// Transform whose seeds are the contour cells (distance to the contour).
  const FeatureTransform* transform = nullptr;
  /// For every grid cell that is a contour cell, its segment of the DCE
  /// partition (-1 elsewhere).
  const std::vector<int>* segment_of_cell = nullptr;
};

/// The grown skeleton: a cell c is a ridge cell when a 4-neighbour q inside
/// the shape has its generating point on another partition segment, and the
/// two generating points are at least max(2, 0.5 * EDT(c)) cells apart (so a
/// partition vertex on a smooth side, whose two segments meet at a small
/// angle, starts no branch: only cells whose maximal disk touches the
/// contour twice are ridge cells). Both cells of such a pair are kept; the
/// set is then thinned (thin_cells) and restricted to the 8-connected
/// component that holds, or lies nearest to, the EDT maximum.
CellSet grow_skeleton(const GrowingInput& in);

/// Zhang-Suen thinning of `cells` to one-cell-wide 8-connected curves,
/// preserving connectivity; deterministic (sub-iterations in scan order).
void thin_cells(CellSet& cells, int width, int height);

}  // namespace celfx::skeleton
