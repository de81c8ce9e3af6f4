// SPDX-License-Identifier: Apache-2.0
#pragma once
// Discrete Curve Evolution (Latecki & Lakämper; thesis §3.2.21, eq. 3-10):
// a polygon is simplified by removing, one at a time, the vertex of least
// relevance
//
//   K(s1, s2) = beta(s1, s2) l(s1) l(s2) / (l(s1) + l(s2))
//
// where s1, s2 are the sides incident to the vertex, beta their turning
// angle in [0, pi], and l a side's length divided by the total length of the
// input curve. (K is homogeneous of degree 1 in the lengths, so normalising
// by the input's length rather than the current one changes K's values, not
// the order of removal.) Ties — exactly collinear runs, where K = 0 — are
// broken by the smaller l1 l2 / (l1 + l2), which evens out the spacing of the
// vertices kept on straight parts, then by the smaller index: the result is
// deterministic.

#include <vector>

#include "core/skeleton/polyline.h"

namespace celfx::skeleton {

/// The relevance K of eq. 3-10 of the vertex `v` between `u` and `w`;
/// `length_scale` is the total length that normalises l (> 0).
double dce_relevance(const Vec2& u, const Vec2& v, const Vec2& w, double length_scale);

struct DceParams {
  /// Stop when this many vertices remain (at least 3 for a closed polygon,
  /// 2 for an open polyline, whatever is asked).
  int min_vertices = 3;
  /// Closed polygons only: stop as soon as the polygon is convex (the
  /// thesis' other stopping rule) and no vertex of zero relevance
  /// (collinear) is left. Collinear vertices count as convex.
  bool stop_when_convex = false;
};

struct DceResult {
  /// Indices into the input of the vertices kept, increasing.
  std::vector<int> kept;
  /// Indices of the removed vertices, in the order of removal, and the
  /// relevance each had when it was removed (not monotone in general: a
  /// removal changes its neighbours' relevance).
  std::vector<int> removal_order;
  std::vector<double> removal_relevance;
};

/// DCE of `points`, closed (a polygon: every vertex may go) or open (a
/// polyline: the two end points are always kept). Fewer points than the
/// stopping count are returned unchanged.
DceResult discrete_curve_evolution(const Polyline& points, bool closed, const DceParams& params);

}  // namespace celfx::skeleton
