// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 1a: line strength from the Lines input, and regions from the Flats
// (§4.1.32: "R, a closed region of given characters"; each region is one
// continuous surface, §4.1.1).
//
// Choices:
//  - A region is a 4-connected set of flats pixels whose colours lie within
//    `tolerance` (max over RGB) of the colour of the region's first pixel in
//    scan order (its seed). Comparing with the seed rather than with the
//    neighbour keeps an antialiased ramp from chaining two flats into one.
//  - Components smaller than `min_pixels`, or without a pixel whose 3x3
//    neighbourhood is all theirs (the antialiased rim between two flats,
//    however long; specks; anything under 3 pixels wide), are not regions:
//    their pixels join the nearest region.
//  - Line pixels belong to the nearest region too (breadth-first, 4-
//    connected; ties go to the region reached first in scan order), so the
//    regions tile the drawing and meet along the middle of each line, where
//    the boundary vectors are set. Line pixels over transparent flats join
//    as well: the outer contour belongs to the character.
//  - Background (flats alpha below the threshold, not line) is no region.

#include <cstdint>
#include <vector>

#include "core/autoshade/autoshade.h"
#include "core/autoshade/grid.h"

namespace celfx::autoshade {

/// Line strength in [0, 1] per pixel of `lines` (grid of its bounds).
std::vector<float> line_strength(ConstImageView lines, LinesFrom from);

struct Regions {
  GridShape shape;
  std::vector<int32_t> labels;  ///< 0..count-1, kNoRegion outside
  int count = 0;
};

/// Regions of `flats` (>= 3 channels; alpha = channel 3 when present);
/// `line` marks line pixels (1) on the same grid.
Regions find_regions(ConstImageView flats, const std::vector<uint8_t>& line, float tolerance, int min_pixels,
                     float alpha_threshold);

/// Surfaces bounded by the line art (Surfaces::Lines, autoshade.h): colour
/// regions of `regions` that meet along a boundary without a stroke on it
/// are one surface. Two regions' shared boundary is the set of 4-adjacent
/// pixel pairs, one in each; a pair is unstroked when neither pixel is a
/// line pixel (line pixels join their nearest region, so a line drawn along
/// the boundary puts line pixels on both sides of every pair under it).
/// Regions are merged (union-find) when at least half of their shared
/// boundary, and at least `min_open` pairs, are unstroked: a line with a
/// small gap still separates, paint meeting paint does not. Returns the
/// surfaces, numbered in scan order of their first pixel.
Regions merge_unstroked_regions(const Regions& regions, const std::vector<uint8_t>& line, int min_open = 3);

}  // namespace celfx::autoshade
