// SPDX-License-Identifier: Apache-2.0
#pragma once
// LockMesh: the triangle mesh of a hair lock (§3.2.22): the lock's contour
// points, its joints and a grid of interior points, Delaunay-triangulated
// (OpenCV's cv::Subdiv2D), the triangles outside the lock dropped.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/status.h"

namespace celfx::deform {

using Vec2 = Eigen::Vector2d;

struct LockMesh {
  std::vector<Vec2> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise
  std::vector<int> handles;   ///< the joints' vertices, in the joints' order
  std::vector<int> contour;   ///< the contour's vertices, in contour order
};

struct LockMeshParams {
  /// Spacing of the interior grid and of the contour points (the contour is
  /// resampled by arc length to it), px. The deformation hardly depends on
  /// it (§3.2.22); the cost grows with its inverse square.
  double spacing = 4.0;
};

/// The mesh of the lock bounded by the closed polygon `contour` (>= 3
/// points), with the `joints` (inside the lock) as vertices. Grid points
/// closer than spacing / 2 to the contour or to a joint are left out, so
/// that no triangle is a sliver; a triangle is kept when its centroid lies
/// inside the contour. Fails on a degenerate contour or a joint outside it.
Status build_lock_mesh(LockMesh& mesh, const std::vector<Vec2>& contour, const std::vector<Vec2>& joints,
                       const LockMeshParams& params = {});

/// The closed polygon (>= 2 points, spacing > 0) resampled at arc-length
/// steps of about `spacing` (a whole number of equal steps, >= 3 points),
/// starting at its first point: the mesh's contour points.
std::vector<Vec2> resample_closed(const std::vector<Vec2>& poly, double spacing);

/// Whether p lies inside the closed polygon (even-odd rule).
bool inside_polygon(const std::vector<Vec2>& polygon, const Vec2& p);

}  // namespace celfx::deform
