// SPDX-License-Identifier: Apache-2.0
#pragma once
// Roi: a half-open integer pixel rectangle [x1, x2) x [y1, y2).
//
// Coordinates throughout celfx core are the OFX canonical pixel frame: x grows
// to the right, y grows UP, the origin is the bottom-left of the display
// window. EXR files (y down) are flipped on read and write by core/io, so an
// algorithm never has to know which file format or host its pixels came from.

#include <algorithm>
#include <climits>
#include <cstdint>
#include <ostream>

namespace celfx {

struct Roi {
  int x1 = 0, y1 = 0, x2 = 0, y2 = 0;

  constexpr Roi() = default;
  constexpr Roi(int x1_, int y1_, int x2_, int y2_) : x1(x1_), y1(y1_), x2(x2_), y2(y2_) {}

  constexpr int width() const { return x2 > x1 ? x2 - x1 : 0; }
  constexpr int height() const { return y2 > y1 ? y2 - y1 : 0; }
  constexpr bool empty() const { return x2 <= x1 || y2 <= y1; }
  constexpr int64_t npixels() const { return int64_t(width()) * int64_t(height()); }
  constexpr bool contains(int x, int y) const { return x >= x1 && x < x2 && y >= y1 && y < y2; }
  constexpr bool contains(const Roi& r) const {
    return r.empty() || (r.x1 >= x1 && r.x2 <= x2 && r.y1 >= y1 && r.y2 <= y2);
  }
  /// Grows (or, for negative n, shrinks) every side by n pixels.
  constexpr Roi expanded(int n) const { return Roi(x1 - n, y1 - n, x2 + n, y2 + n); }
  constexpr Roi translated(int dx, int dy) const { return Roi(x1 + dx, y1 + dy, x2 + dx, y2 + dy); }

  friend constexpr bool operator==(const Roi& a, const Roi& b) {
    return a.x1 == b.x1 && a.y1 == b.y1 && a.x2 == b.x2 && a.y2 == b.y2;
  }
  friend constexpr bool operator!=(const Roi& a, const Roi& b) { return !(a == b); }
};

/// Intersection; empty when the rectangles do not overlap.
constexpr Roi roi_intersection(const Roi& a, const Roi& b) {
  Roi r(std::max(a.x1, b.x1), std::max(a.y1, b.y1), std::min(a.x2, b.x2), std::min(a.y2, b.y2));
  return r.empty() ? Roi() : r;
}

/// Smallest rectangle holding both; an empty operand is ignored.
constexpr Roi roi_union(const Roi& a, const Roi& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return Roi(std::min(a.x1, b.x1), std::min(a.y1, b.y1), std::max(a.x2, b.x2), std::max(a.y2, b.y2));
}

inline std::ostream& operator<<(std::ostream& os, const Roi& r) {
  return os << "[" << r.x1 << "," << r.y1 << " - " << r.x2 << "," << r.y2 << ")";
}

}  // namespace celfx
