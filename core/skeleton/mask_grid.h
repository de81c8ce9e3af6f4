// SPDX-License-Identifier: Apache-2.0
#pragma once
// MaskGrid: a binary shape on a pixel grid placed in the canonical frame,
// and its outer contour: the input of skeleton extraction (§3.2.21: "the
// contours of hair strands are rasterized to a binary image").

#include <array>
#include <cstdint>
#include <vector>

#include "core/image/image.h"
#include "core/skeleton/polyline.h"
#include "core/status.h"

namespace celfx::skeleton {

/// Cell (i, j), 0 <= i < width, 0 <= j < height, is the canonical pixel
/// (x0 + i, y0 + j); rows go up like the canonical frame's.
struct MaskGrid {
  int x0 = 0, y0 = 0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> inside;  ///< width * height, row-major, 1 = shape

  bool at(int i, int j) const {
    return i >= 0 && j >= 0 && i < width && j < height && inside[size_t(j) * size_t(width) + size_t(i)];
  }
  /// Centre of cell (i, j) in the canonical frame.
  Vec2 centre(int i, int j) const { return Vec2(x0 + i + 0.5, y0 + j + 0.5); }
};

/// The pixels of `mask` whose channel `channel` is > threshold (0.5 by
/// default), on a grid over their bounding box with one empty cell of
/// margin, so that the shape never touches the grid's edge. Non-finite
/// values read as outside.
Status mask_grid_from_image(MaskGrid& grid, ConstImageView mask, int channel, float threshold = 0.5f);

/// The pixels whose centres lie inside the closed polygon `polygon`
/// (even-odd rule), with the same one-cell margin.
Status mask_grid_from_polygon(MaskGrid& grid, const Polyline& polygon);

/// The outer boundary of the largest 8-connected component of `grid`, as
/// the ordered centres of its boundary cells (a closed polygon), and that
/// component alone, holes filled, in `filled` (same placement as grid).
/// Other components are dropped: a hair lock is one piece.
Status outer_contour(Polyline& contour, std::vector<std::array<int, 2>>& contour_cells, MaskGrid& filled,
                     const MaskGrid& grid);

}  // namespace celfx::skeleton
