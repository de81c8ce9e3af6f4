// SPDX-License-Identifier: Apache-2.0
#pragma once
// The crossing point Q as a function of the display point p, for one
// receiving plane and one light: the composition of the eye ray's hit on
// the plane (P, geometry.h's receiving_point) and the crossing of P's
// segment to the light with the billboard (billboard_crossing) is a
// projective map of the display plane, so
//
//   P = (px, py, pz) / w,   Q = (qx, qy) / qw
//
// with every one of px .. qw an affine function c + a x + b y of p. Where
// the pixel sees the plane and the crossing exists is where w > 0 and
// side >= 0 (then qw > 0 too): half-planes of the display. So the region a
// shadow can reach, and the caster region a display region reads, are
// convex polygons computed exactly by clipping (shadow_region.h), and a row
// of pixels meets them in one interval (shadow_on_plane.h).

#include <optional>
#include <vector>

#include "core/shadow/geometry.h"

namespace celfx::shadow {

/// c + a x + b y.
struct Affine {
  double c = 0, a = 0, b = 0;
  double operator()(double x, double y) const { return c + a * x + b * y; }
};

inline Affine operator+(const Affine& f, const Affine& g) { return {f.c + g.c, f.a + g.a, f.b + g.b}; }
inline Affine operator-(const Affine& f, const Affine& g) { return {f.c - g.c, f.a - g.a, f.b - g.b}; }
inline Affine operator*(double k, const Affine& f) { return {k * f.c, k * f.a, k * f.b}; }

/// One receiving plane seen through the camera, lit by one light.
struct CrossingMap {
  /// false: nothing of this plane is shadowed by this light (light on the
  /// plane's unlit side, light in the billboard plane, eye in the plane,
  /// eye rays parallel to it).
  bool active = false;
  Affine px, py, pz, w;  ///< the receiving point P (lateral applied); w > 0 where seen
  Affine qx, qy, qw;     ///< the crossing point Q; qw > 0 where valid
  Affine side;           ///< >= 0 where the crossing exists
  /// How far the display point moves per pixel of a 3D move of the point it
  /// sees parallel to the display plane: P + v (v.z = 0) is seen at
  /// p + shift(p) (v.x, v.y). Positive where the plane is seen: 1 for an
  /// orthographic camera, 1 / s for a pinhole (s the eye ray's parameter at
  /// P, 1 on the display plane), which is affine in p (used to bound the
  /// shadow of a moving scene, shadow_region_bound).
  Affine shift;
  Light light;
};

/// The map of `plane` seen by `camera` (image_height resolves a pinhole
/// distance of 0) with the receiving point moved by (-lateral, 0, 0), lit
/// by `light`.
CrossingMap crossing_map(const Camera& camera, double image_height, const Plane& plane, double lateral,
                         const Light& light);

/// The maps of a whole scene, [receiver][light]: receiver 0 is the ground,
/// receiver i > 0 is scene.objects[i - 1]'s plane.
std::vector<std::vector<CrossingMap>> scene_crossing_maps(const Scene& scene, double image_height);

/// The crossing point Q of display point (x, y), or empty where the pixel
/// does not see the plane or the segment to the light misses the billboard.
/// Agrees with billboard_crossing(receiving_point(...)) to rounding.
std::optional<Vec3> crossing_at(const CrossingMap& m, double x, double y);

/// The receiving point P of display point (x, y), or empty where the pixel
/// does not see the plane.
std::optional<Vec3> receiving_point_at(const CrossingMap& m, double x, double y);

/// The half-planes f >= 0 where the crossing exists (w >= 0, side >= 0),
/// plus, when `box` is not empty, those where Q lies in `box` (continuous
/// coordinates, [x1, x2] x [y1, y2]).
std::vector<Affine> crossing_conditions(const CrossingMap& m, const Roi& box);

/// A point of the display plane.
struct Point2 {
  double x = 0, y = 0;
};

/// The part of convex polygon `poly` where f >= 0 (Sutherland-Hodgman).
std::vector<Point2> clip_polygon(const std::vector<Point2>& poly, const Affine& f);

/// The rectangle [x1, x2] x [y1, y2] as a polygon.
std::vector<Point2> polygon_of(const Roi& r);

/// The interval of x in [lo, hi] where every f(x, y) >= 0 on the row at
/// height y; false when it is empty.
bool row_interval(const std::vector<Affine>& conditions, double y, double& lo, double& hi);

}  // namespace celfx::shadow
