// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 1b: strokes of the line art (§4.1.2, §4.1.31): centrelines by
// thinning, traced into polylines with tangents, classified as open, closed
// or connected, and the T-junctions where one stroke ends on another.
//
// Choices:
//  - Centrelines: Zhang-Suen thinning of the line mask, then the corner
//    pixels of 4-connected staircases removed, so a centreline is 8-connected
//    and one pixel wide and a pixel with 3 or more centreline neighbours is a
//    true junction.
//  - Tracing: a stroke runs between nodes (ends: 1 neighbour; junctions: 3 or
//    more, adjacent junction pixels form one junction); a loop with no node
//    is a closed stroke. Open: both ends free; connected: an end at a
//    junction.
//  - Tangents: the centroid of the `window` points ahead along the traced
//    polyline minus the centroid of the `window` points behind (wrapping on
//    closed strokes), normalised: a smoothed central difference, which
//    averages the pixel staircase out (within 9 degrees (RMS 3) on a drawn circle of
//    radius 30 at window 4, tested).
//  - T-junction: a junction of exactly three stroke ends where two of them
//    continue each other (directions within 35 degrees of opposite): those
//    form the occluding contour (the bar), the third is the visible part of
//    the occluded contour (the stem), §4.1.31 / Fig. 4-7.

#include <array>
#include <cstdint>
#include <vector>

#include "core/autoshade/grid.h"

namespace celfx::autoshade {

/// One-pixel-wide centrelines of `mask` (non-zero = line), 1 on the centreline.
std::vector<uint8_t> thin_centrelines(GridShape shape, std::vector<uint8_t> mask);

enum class StrokeKind { Open, Closed, Connected };

struct Stroke {
  std::vector<std::array<int, 2>> points;      ///< pixel (x, y) along the centreline
  std::vector<std::array<float, 2>> tangents;  ///< unit, in the direction of travel
  std::vector<float> arc;                      ///< arc length from the first point, pixels
  StrokeKind kind = StrokeKind::Open;
  int start_junction = -1, end_junction = -1;  ///< junction ids at the ends, -1 when free
  float length() const { return arc.empty() ? 0.0f : arc.back(); }
};

struct TJunction {
  std::array<int, 2> at{};  ///< junction pixel
  int stem = -1;            ///< stroke index of the occluded contour
  bool stem_starts_here = true;  ///< the stem's first point (else its last) is at the junction
  int bar[2] = {-1, -1};    ///< the two strokes of the occluding contour
};

struct StrokeSet {
  std::vector<Stroke> strokes;
  std::vector<TJunction> t_junctions;
};

/// Traces the centrelines of `skeleton` (from thin_centrelines) into strokes
/// of at least 2 points, with tangents over `window` points each side.
StrokeSet trace_stroke_centrelines(GridShape shape, const std::vector<uint8_t>& skeleton, int window);

/// Finds the T-junctions among `set`'s strokes (fills set.t_junctions).
void find_t_junctions(StrokeSet& set);

/// For every pixel within `radius` (chessboard) of a centreline, the stroke
/// point nearest to it (breadth-first from every centreline pixel; ties go
/// to the point reached first in scan order); -1 elsewhere.
struct StrokePointMap {
  std::vector<int32_t> stroke, point;
};
StrokePointMap map_nearest_stroke_points(GridShape shape, const StrokeSet& set, int radius);

}  // namespace celfx::autoshade
