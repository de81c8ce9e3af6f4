// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/shadow_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/shadow/crossing_map.h"

namespace celfx::shadow {
namespace {

// The display pixels whose centres may lie in `poly`, with one pixel of
// margin; `limit` bounds it (poly is inside limit's closure).
Roi pixels_of(const std::vector<Point2>& poly, const Roi& limit) {
  if (poly.size() < 3) return Roi();
  double x1 = std::numeric_limits<double>::infinity(), y1 = x1, x2 = -x1, y2 = -x1;
  for (const Point2& p : poly) {
    x1 = std::min(x1, p.x);
    x2 = std::max(x2, p.x);
    y1 = std::min(y1, p.y);
    y2 = std::max(y2, p.y);
  }
  if (!(x1 <= x2 && y1 <= y2)) return Roi();
  auto lo = [](double v, int l) { return int(std::max(double(l), std::floor(v - 0.5) - 1)); };
  auto hi = [](double v, int h) { return int(std::min(double(h), std::ceil(v - 0.5) + 2)); };
  const Roi r(lo(x1, limit.x1), lo(y1, limit.y1), hi(x2, limit.x2), hi(y2, limit.y2));
  return roi_intersection(r, limit);
}

std::vector<Point2> clipped(std::vector<Point2> poly, const std::vector<Affine>& conds) {
  for (const Affine& f : conds) {
    poly = clip_polygon(poly, f);
    if (poly.size() < 3) return {};
  }
  return poly;
}

Roi scaled_about_centre(const Roi& r, double s) {
  const double cx = 0.5 * (r.x1 + r.x2), cy = 0.5 * (r.y1 + r.y2);
  const double hw = 0.5 * s * r.width(), hh = 0.5 * s * r.height();
  return Roi(int(std::floor(cx - hw)), int(std::floor(cy - hh)), int(std::ceil(cx + hw)), int(std::ceil(cy + hh)));
}

}  // namespace

Roi shadow_region(const Scene& scene, const Roi& caster_bounds, const Roi& display_window, double limit_scale) {
  if (caster_bounds.empty() || display_window.empty()) return Roi();
  const double scale = std::isfinite(limit_scale) && limit_scale > 0 ? limit_scale : 1.0;
  const Roi limit = scaled_about_centre(display_window, scale);
  const auto maps = scene_crossing_maps(scene, double(caster_bounds.height()));
  const Roi box = caster_bounds.expanded(1);
  Roi out;
  for (size_t k = 0; k < maps.size(); ++k) {
    Roi area = limit;
    if (k > 0) {
      const ObjectPlane& o = scene.objects[k - 1];
      area = o.matte.valid() ? roi_intersection(limit, o.matte.bounds()) : Roi();
      if (area.empty()) continue;
    }
    for (const CrossingMap& m : maps[k]) {
      if (!m.active) continue;
      out = roi_union(out, pixels_of(clipped(polygon_of(area), crossing_conditions(m, box)), area));
    }
  }
  return out;
}

Roi caster_region_needed(const Scene& scene, const Roi& window, const Roi& caster_bounds) {
  if (window.empty() || caster_bounds.empty()) return Roi();
  const auto maps = scene_crossing_maps(scene, double(caster_bounds.height()));
  const Roi box = caster_bounds.expanded(1);
  double x1 = std::numeric_limits<double>::infinity(), y1 = x1, x2 = -x1, y2 = -x1;
  for (size_t k = 0; k < maps.size(); ++k) {
    Roi area = window;
    if (k > 0) {
      const ObjectPlane& o = scene.objects[k - 1];
      area = o.matte.valid() ? roi_intersection(window, o.matte.bounds()) : Roi();
      if (area.empty()) continue;
    }
    for (const CrossingMap& m : maps[k]) {
      if (!m.active) continue;
      const std::vector<Point2> poly = clipped(polygon_of(area), crossing_conditions(m, box));
      for (const Point2& p : poly) {
        const double qw = m.qw(p.x, p.y);
        const double qx = m.qx(p.x, p.y) / qw, qy = m.qy(p.x, p.y) / qw;
        if (!(qw > 0) || !std::isfinite(qx) || !std::isfinite(qy)) return caster_bounds;  // Q at infinity
        x1 = std::min(x1, qx);
        x2 = std::max(x2, qx);
        y1 = std::min(y1, qy);
        y2 = std::max(y2, qy);
      }
    }
  }
  if (!(x1 <= x2 && y1 <= y2)) return Roi();
  // Taps of a bilinear read at q reach the pixels floor(q - 0.5) .. +1.
  const Roi r(int(std::floor(x1 - 0.5)) - 1, int(std::floor(y1 - 0.5)) - 1, int(std::floor(x2 - 0.5)) + 3,
              int(std::floor(y2 - 0.5)) + 3);
  return roi_intersection(r, caster_bounds);
}

}  // namespace celfx::shadow
