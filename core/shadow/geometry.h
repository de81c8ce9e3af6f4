// SPDX-License-Identifier: Apache-2.0
#pragma once
// Geometry of the ShadowCaster scene (scene.h): eye rays, receiving planes,
// and where a receiving point's segment to the light crosses the billboard.
// Units are pixels of the scene frame (x right, y up, z away from the
// viewer). Degenerate configurations never produce NaN: the functions that
// can fail return an empty std::optional, and each says when.

#include <cmath>
#include <optional>

#include "core/image/roi.h"
#include "core/shadow/scene.h"

namespace celfx::shadow {

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

constexpr double kPi = 3.14159265358979323846;
inline double radians(double deg) { return deg * kPi / 180.0; }

/// The plane n . X + d = 0; n need not be unit length. Its lit side is
/// n . X + d > 0 (where n points).
struct Plane {
  Vec3 n{0, 1, 0};
  double d = 0;
};

/// Signed height of X above `p`, in units of |n| (positive on the lit side).
inline double height_above(const Plane& p, const Vec3& x) { return dot(p.n, x) + p.d; }

/// The ground of scene.h: through (pivot_x, level, 0), unit normal
/// Rz(rotation) * (0, cos(gradient), -sin(gradient)).
Plane plane_of_ground(const Ground& g);

/// The receiving plane of a background object (§4.2.35): z = depth, lit
/// from the camera's side (normal (0, 0, -1)).
Plane plane_of_object(double depth);

/// A camera for a display window: centre at the window's centre, pinhole
/// distance (height/2)/tan(fov/2) (0 when fov_deg <= 0, orthographic).
Camera camera_for_display(double fov_deg, double elevation_deg, const Roi& display_window);

/// The pinhole distance of `c`: c.distance, or when that is <= 0 the one
/// derived from fov and `image_height` (the caster image's height).
/// Meaningless for an orthographic camera (fov_deg <= 0).
double pinhole_distance(const Camera& c, double image_height);

/// The eye ray of a display point: origin (x, y, 0) on the display plane,
/// direction `dir` (not normalised); the ray's points are origin + t dir for
/// t > t_min: a pinhole's eye is at t = -1, so t_min = -1 (only what lies
/// ahead of the eye is seen); an orthographic ray has t_min = -infinity.
struct EyeRay {
  Vec3 origin{0, 0, 0};
  Vec3 dir{0, 0, 1};
  double t_min = -1;
};

/// Position of a pinhole camera's eye (see scene.h); `image_height` resolves
/// a distance of 0. Empty for an orthographic camera.
std::optional<Vec3> eye_position(const Camera& c, double image_height);

/// The eye ray through the display point (x, y) (a pixel centre is
/// (i + 0.5, j + 0.5)).
EyeRay eye_ray(const Camera& c, double x, double y, double image_height);

/// Parameter t of the hit of `ray` on `plane`. Empty when the ray is
/// parallel to the plane, or the hit is not ahead of the eye (t <= t_min:
/// the plane seen "behind the camera").
std::optional<double> intersect(const EyeRay& ray, const Plane& plane);

/// The point seen on `plane` through the display point (x, y): the hit of
/// the eye ray, then moved by (-lateral, 0, 0) (Ground::lateral). Empty as
/// for intersect().
std::optional<Vec3> receiving_point(const Camera& c, const Plane& plane, double x, double y, double image_height,
                                    double lateral = 0);

/// Whether `light` shines on the lit side of `plane`: a point light above it
/// (height > 0), a directional light travelling against its normal.
bool lights_side(const Light& light, const Plane& plane);

/// Whether `light` can cast a shadow of the billboard at all: false for a
/// point light in the billboard plane (|z| at most 1e-9 pixels) or a
/// directional light travelling parallel to it, and for non-finite or zero
/// directions.
bool casts_from_billboard(const Light& light);

/// Q, where the segment from the receiving point P to the light crosses the
/// billboard z = 0 (§4.2.22's shadow test, analytically). Point light: the
/// segment P..L; directional: the half-line from P towards the light. Empty
/// when there is no crossing (P and the light on the same side of the
/// billboard) or casts_from_billboard(light) is false. P on the billboard
/// gives Q = P.
std::optional<Vec3> billboard_crossing(const Vec3& p, const Light& light);

}  // namespace celfx::shadow
