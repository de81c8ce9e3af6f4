// SPDX-License-Identifier: Apache-2.0
#pragma once
// Polyline: points in the canonical pixel frame (x right, y up; a pixel's
// centre is (x + 0.5, y + 0.5)), and the arc-length tools that put the
// joints of two key frames in correspondence.

#include <vector>

#include <Eigen/Core>

namespace celfx::skeleton {

using Vec2 = Eigen::Vector2d;
/// An ordered list of points; open unless a function says it is closed.
using Polyline = std::vector<Vec2>;

/// Sum of the segment lengths of the open polyline `p` (0 for < 2 points).
double polyline_length(const Polyline& p);

/// Arc length of each vertex divided by the total length: p.size() values,
/// 0 first and 1 last (all 0 when the length is 0).
std::vector<double> arclength_fractions(const Polyline& p);

/// The points of `p` at the given arc-length fractions (each clamped to
/// [0, 1]), linearly interpolated along the segments. Used to give key B
/// the same joints as key A: sample B's trunk at A's joint fractions.
Polyline resample_at_fractions(const Polyline& p, const std::vector<double>& fractions);

}  // namespace celfx::skeleton
