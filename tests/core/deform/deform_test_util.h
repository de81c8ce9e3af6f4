// SPDX-License-Identifier: Apache-2.0
#pragma once
// A straight test lock and the geometry checks of the deformation tests.
#include <cmath>
#include <vector>

#include "core/deform/lock_mesh.h"

namespace celfx::deform::testing {

/// The rectangle [0, length] x [-half, half] as a closed polygon, corners
/// only (build_lock_mesh resamples it).
inline std::vector<Vec2> strip_contour(double length, double half) {
  return {Vec2(0, -half), Vec2(length, -half), Vec2(length, half), Vec2(0, half)};
}

/// `count` joints evenly on the strip's mid line, inset by `inset`.
inline std::vector<Vec2> strip_joints(double length, int count, double inset) {
  std::vector<Vec2> j;
  for (int k = 0; k < count; ++k) j.push_back(Vec2(inset + (length - 2 * inset) * k / (count - 1), 0));
  return j;
}

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether segments ab and cd cross properly (touching ends do not count).
inline bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

/// Whether the closed polygon is simple (no two non-adjacent sides cross).
inline bool is_simple(const std::vector<Vec2>& p) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  return true;
}

}  // namespace celfx::deform::testing
