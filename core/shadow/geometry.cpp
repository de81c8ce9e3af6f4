// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/geometry.h"

#include <limits>

namespace celfx::shadow {

namespace {
// A point light this close to the billboard plane, or a directional light
// whose unit direction has a z this small, lies in it (as the GPU path).
constexpr double kInPlane = 1e-9;

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
}  // namespace

Plane plane_of_ground(const Ground& g) {
  const double gr = radians(g.gradient_deg), rr = radians(g.rotation_deg);
  Plane p;
  // Rz(r) * (0, cos g, -sin g)
  p.n = {-std::sin(rr) * std::cos(gr), std::cos(rr) * std::cos(gr), -std::sin(gr)};
  p.d = -(p.n[0] * g.pivot_x + p.n[1] * g.level);
  return p;
}

Plane plane_of_object(double depth) { return Plane{{0, 0, -1}, depth}; }

Camera camera_for_display(double fov_deg, double elevation_deg, const Roi& display_window) {
  Camera c;
  c.fov_deg = fov_deg > 0 ? fov_deg : 0;
  c.elevation_deg = elevation_deg;
  c.centre_x = 0.5 * (double(display_window.x1) + double(display_window.x2));
  c.centre_y = 0.5 * (double(display_window.y1) + double(display_window.y2));
  c.distance = c.fov_deg > 0 ? pinhole_distance(c, double(display_window.height())) : 0;
  return c;
}

double pinhole_distance(const Camera& c, double image_height) {
  if (c.distance > 0) return c.distance;
  return 0.5 * image_height / std::tan(0.5 * radians(c.fov_deg));
}

std::optional<Vec3> eye_position(const Camera& c, double image_height) {
  if (!(c.fov_deg > 0)) return std::nullopt;
  const double e = radians(c.elevation_deg), dist = pinhole_distance(c, image_height);
  return Vec3{c.centre_x, c.centre_y + dist * std::sin(e), -dist * std::cos(e)};
}

EyeRay eye_ray(const Camera& c, double x, double y, double image_height) {
  EyeRay r;
  r.origin = {x, y, 0};
  if (auto eye = eye_position(c, image_height)) {
    r.dir = r.origin - *eye;
    r.t_min = -1;
  } else {
    const double e = radians(c.elevation_deg);
    r.dir = {0, -std::sin(e), std::cos(e)};
    r.t_min = -std::numeric_limits<double>::infinity();
  }
  return r;
}

std::optional<double> intersect(const EyeRay& ray, const Plane& plane) {
  const double den = dot(plane.n, ray.dir);
  if (den == 0 || !std::isfinite(den)) return std::nullopt;
  const double t = -height_above(plane, ray.origin) / den;
  if (!std::isfinite(t) || !(t > ray.t_min)) return std::nullopt;
  return t;
}

std::optional<Vec3> receiving_point(const Camera& c, const Plane& plane, double x, double y, double image_height,
                                    double lateral) {
  const EyeRay ray = eye_ray(c, x, y, image_height);
  const std::optional<double> t = intersect(ray, plane);
  if (!t) return std::nullopt;
  Vec3 p = ray.origin + (*t) * ray.dir;
  p[0] -= lateral;
  return p;
}

bool lights_side(const Light& light, const Plane& plane) {
  if (light.kind == LightKind::Point) return height_above(plane, light.position) > 0;
  return dot(plane.n, light.position) < 0;
}

bool casts_from_billboard(const Light& light) {
  const Vec3& v = light.position;
  if (!finite(v)) return false;
  if (light.kind == LightKind::Point) return std::abs(v[2]) > kInPlane;
  const double len = norm(v);
  return len > 0 && std::abs(v[2]) / len > kInPlane;
}

std::optional<Vec3> billboard_crossing(const Vec3& p, const Light& light) {
  if (!casts_from_billboard(light) || !finite(p)) return std::nullopt;
  const Vec3& v = light.position;
  if (light.kind == LightKind::Point) {
    // P + tau (L - P) with tau = P.z / (P.z - L.z) in [0, 1].
    if (p[2] * v[2] > 0) return std::nullopt;
    const double tau = p[2] / (p[2] - v[2]);
    Vec3 q = p + tau * (v - p);
    q[2] = 0;
    return q;
  }
  // P - u D with u = P.z / D.z >= 0 (towards the light, against its travel).
  if (p[2] * v[2] < 0) return std::nullopt;
  const double u = p[2] / v[2];
  Vec3 q = p - u * v;
  q[2] = 0;
  return q;
}

}  // namespace celfx::shadow
