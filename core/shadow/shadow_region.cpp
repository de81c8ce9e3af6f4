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

// A rectangle in continuous display coordinates, as a polygon.
std::vector<Point2> rectangle(double x1, double y1, double x2, double y2) {
  return {{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}};
}

// How far below and left of the limit a display point may lie and still be
// moved into it (shadow_region_bound's ground case): far enough for any
// image, short of where doubles lose the pixel.
constexpr double kPreimageReach = 1e8;

// The polygon's vertices, each also moved by shift(p) * (dx, dy) for the
// corners of [0, vx] x [0, vy] (vx, vy of any sign): the moved polygon's
// bounding box is theirs (shift is affine, so its extremes are at vertices).
std::vector<Point2> swept_vertices(const std::vector<Point2>& poly, const Affine& shift, double vx, double vy) {
  std::vector<Point2> out;
  for (const Point2& p : poly) {
    const double a = std::max(0.0, shift(p.x, p.y));
    for (double sx : {0.0, vx})
      for (double sy : {0.0, vy}) out.push_back({p.x + a * sx, p.y + a * sy});
  }
  return out;
}

// The ground's case of shadow_region_bound for one light's map over the
// caster box extended by (ex, ey) down and left: every display point the
// moved shadow can reach, within the limit.
Roi ground_bound(const CrossingMap& m, const Roi& caster_bounds, double ex, double ey, const Roi& limit) {
  const Roi box(caster_bounds.x1 - int(std::ceil(ex)), caster_bounds.y1 - int(std::ceil(ey)), caster_bounds.x2,
                caster_bounds.y2);
  std::vector<Affine> conds = crossing_conditions(m, box.expanded(1));
  // Points that a move of shift * (0..ex, 0..ey) can carry into the limit.
  conds.push_back(Affine{-double(limit.x1), 1, 0} + ex * m.shift);
  conds.push_back(Affine{double(limit.x2), -1, 0});
  conds.push_back(Affine{-double(limit.y1), 0, 1} + ey * m.shift);
  conds.push_back(Affine{double(limit.y2), 0, -1});
  const std::vector<Point2> start = rectangle(limit.x1 - kPreimageReach, limit.y1 - kPreimageReach,
                                              double(limit.x2), double(limit.y2));
  return pixels_of(swept_vertices(clipped(start, conds), m.shift, ex, ey), limit);
}

// The object plane's case: the shadow moves by k (0..vx, 0..vy) in 3D.
Roi object_bound(const CrossingMap& m, const Roi& caster_bounds, double vx, double vy, const Roi& area) {
  const double a = std::abs(m.shift(0.5 * (area.x1 + area.x2), 0.5 * (area.y1 + area.y2)));
  const int reach = int(std::ceil(a * std::max(std::abs(vx), std::abs(vy)))) + 1;
  const std::vector<Point2> poly =
      clipped(polygon_of(area.expanded(reach)), crossing_conditions(m, caster_bounds.expanded(1)));
  return pixels_of(swept_vertices(poly, m.shift, vx, vy), area);
}

}  // namespace

Roi shadow_region_limit(const Roi& display_window, double limit_scale) {
  const double scale = std::isfinite(limit_scale) && limit_scale > 0 ? limit_scale : 1.0;
  return scaled_about_centre(display_window, scale);
}

Roi shadow_region_bound(const Scene& lowest, const SceneMotion& motion, const Roi& caster_bounds,
                        const Roi& display_window, double limit_scale) {
  if (caster_bounds.empty() || display_window.empty()) return Roi();
  const Roi limit = shadow_region_limit(display_window, limit_scale);
  const double rise = std::isfinite(motion.level_range) ? std::max(0.0, motion.level_range) : 0.0;
  const double slide = std::isfinite(motion.anchor_range) ? std::max(0.0, motion.anchor_range) : 0.0;
  const double lift = std::isfinite(motion.anchor_lift_range) ? std::max(0.0, motion.anchor_lift_range) : 0.0;
  const auto maps = scene_crossing_maps(lowest, double(caster_bounds.height()));
  const bool ground_slides = std::abs(plane_of_ground(lowest.ground).n[0]) < 1e-12;
  Roi out;
  for (size_t k = 0; k < maps.size(); ++k) {
    Roi area = limit;
    double depth = 0;
    if (k > 0) {
      const ObjectPlane& o = lowest.objects[k - 1];
      area = o.matte.valid() ? roi_intersection(limit, o.matte.bounds()) : Roi();
      if (area.empty()) continue;
      depth = o.depth;
    }
    for (size_t l = 0; l < maps[k].size(); ++l) {
      const CrossingMap& m = maps[k][l];
      const bool point = m.light.kind == LightKind::Point;
      const bool follows = point && l < motion.follows_anchor.size() && motion.follows_anchor[l];
      const double follow = follows ? slide : 0.0;
      const double light_rise = follows && lift > 0 ? lift : rise;
      // A light rising apart from the ground may cross to its lit side.
      if (k == 0 && ((follow > 0 && !ground_slides) || (follows && lift > 0)) && casts_from_billboard(m.light)) {
        out = roi_union(out, limit);
        continue;
      }
      if (!m.active) continue;
      if (k == 0) {
        out = roi_union(out, ground_bound(m, caster_bounds, follow, rise, limit));
      } else {
        const double lz = m.light.position[2];
        const double ratio = point && lz != 0 ? depth / lz : 0.0;
        out = roi_union(out, object_bound(m, caster_bounds, ratio * follow, point ? ratio * light_rise : 0.0, area));
      }
    }
  }
  return out;
}

Roi shadow_region(const Scene& scene, const Roi& caster_bounds, const Roi& display_window, double limit_scale) {
  if (caster_bounds.empty() || display_window.empty()) return Roi();
  const Roi limit = shadow_region_limit(display_window, limit_scale);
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
