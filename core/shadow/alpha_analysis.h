// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the shadow needs to know about a frame's alpha: where the character
// stands (the lowest opaque row, §4.2.23), where its mass is (the median
// point, §4.2.32) and where it is at all (its bounds). Rules: see shadow.h;
// `alpha` is any image and `channel` the channel to read (3 for RGBA).
// Results are exact and identical for any thread count (sums are taken in
// fixed blocks of rows and added in order).

#include <optional>

#include "core/image/image.h"
#include "core/shadow/crossing_map.h"

namespace celfx::shadow {

/// The alpha above which a pixel counts as opaque for the ground level: half
/// coverage, so an antialiased bottom edge puts the ground where the edge
/// is seen.
constexpr float kOpaqueThreshold = 0.5f;

/// The lowest row (smallest y, rows grow up) holding a pixel whose alpha
/// exceeds `threshold` (§4.2.23: the virtual ground starts there). The ground
/// level is that row's bottom edge, y itself. Empty when no pixel is opaque
/// (an empty alpha has no ground).
std::optional<int> lowest_opaque_row(ConstImageView alpha, int channel, float threshold = kOpaqueThreshold,
                                     int nthreads = 0);

/// The median point of the alpha distribution (§4.2.32): x such that half
/// the alpha mass lies left of it, y such that half lies below, each
/// interpolated within the pixel that crosses the half (a pixel's mass
/// spread uniformly over its square). A translated alpha gives a median
/// translated by the same amount. Empty when the alpha has no mass.
std::optional<Point2> alpha_median_point(ConstImageView alpha, int channel, int nthreads = 0);

/// Smallest rectangle holding every pixel of alpha > 0 (empty: none).
Roi alpha_bounds(ConstImageView alpha, int channel, int nthreads = 0);

/// The three at once, in one pass over the pixels.
struct AlphaAnalysis {
  Roi bounds;                     ///< alpha_bounds
  std::optional<int> lowest_row;  ///< lowest_opaque_row
  std::optional<Point2> median;   ///< alpha_median_point
};
AlphaAnalysis analyse_alpha(ConstImageView alpha, int channel, float threshold = kOpaqueThreshold,
                            int nthreads = 0);

}  // namespace celfx::shadow
