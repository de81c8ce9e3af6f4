// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/crossing_map.h"

#include <algorithm>
#include <cmath>

namespace celfx::shadow {

namespace {
double sign(double v) { return v > 0 ? 1.0 : -1.0; }
}  // namespace

CrossingMap crossing_map(const Camera& camera, double image_height, const Plane& plane, double lateral,
                         const Light& light) {
  CrossingMap m;
  m.light = light;
  if (!casts_from_billboard(light) || !lights_side(light, plane)) return m;
  const Affine X{0, 1, 0}, Y{0, 0, 1};
  const Vec3& n = plane.n;
  // P = (Pw) / w with every component affine in the display point o = (X, Y, 0).
  Affine P[3], w;
  if (const std::optional<Vec3> eye = eye_position(camera, image_height)) {
    // P = E + s (o - E), s = -h / (n . (o - E)), h = height of the eye; seen
    // where s > 0.
    const Vec3& E = *eye;
    const double h = height_above(plane, E);
    if (h == 0 || !std::isfinite(h)) return m;
    const Affine den = n[0] * X + n[1] * Y + Affine{-dot(n, E), 0, 0};
    const Affine o[3] = {X, Y, Affine{}};
    for (int i = 0; i < 3; ++i) P[i] = E[size_t(i)] * den - h * (o[i] - Affine{E[size_t(i)], 0, 0});
    w = den;
    const double s = -sign(h);  // makes w > 0 exactly where s > 0
    for (Affine& f : P) f = s * f;
    w = s * w;
    m.shift = (1.0 / std::abs(h)) * w;  // 1 / s = -(n . (o - E)) / h
  } else {
    // P = o + t d, t = -(n . o + d0) / (n . d).
    const double e = radians(camera.elevation_deg);
    const Vec3 d{0, -std::sin(e), std::cos(e)};
    const double nd = dot(n, d);
    if (nd == 0 || !std::isfinite(nd)) return m;
    const Affine no = n[0] * X + n[1] * Y + Affine{plane.d, 0, 0};
    const Affine o[3] = {X, Y, Affine{}};
    for (int i = 0; i < 3; ++i) P[i] = nd * o[i] - d[size_t(i)] * no;
    w = Affine{nd, 0, 0};
    const double s = sign(nd);
    for (Affine& f : P) f = s * f;
    w = s * w;
    m.shift = Affine{1, 0, 0};
  }
  P[0] = P[0] - lateral * w;
  m.px = P[0];
  m.py = P[1];
  m.pz = P[2];
  m.w = w;
  const Vec3& v = light.position;
  if (light.kind == LightKind::Point) {
    // Q = (P.z L - L.z P) / (P.z - L.z); the crossing exists where
    // P.z L.z <= 0, and there the denominator has the sign of -L.z.
    const double s = -sign(v[2]);
    m.qx = s * (v[0] * P[2] - v[2] * P[0]);
    m.qy = s * (v[1] * P[2] - v[2] * P[1]);
    m.qw = s * (P[2] - v[2] * w);
    m.side = s * P[2];
  } else {
    // Q = P - (P.z / D.z) D; the crossing exists where P.z D.z >= 0.
    m.qx = P[0] - (v[0] / v[2]) * P[2];
    m.qy = P[1] - (v[1] / v[2]) * P[2];
    m.qw = w;
    m.side = sign(v[2]) * P[2];
  }
  m.active = true;
  return m;
}

std::vector<std::vector<CrossingMap>> scene_crossing_maps(const Scene& scene, double image_height) {
  std::vector<Plane> planes{plane_of_ground(scene.ground)};
  for (const ObjectPlane& o : scene.objects) planes.push_back(plane_of_object(o.depth));
  std::vector<std::vector<CrossingMap>> maps(planes.size());
  for (size_t i = 0; i < planes.size(); ++i)
    for (const Light& l : scene.lights)
      maps[i].push_back(crossing_map(scene.camera, image_height, planes[i], scene.ground.lateral, l));
  return maps;
}

std::optional<Vec3> receiving_point_at(const CrossingMap& m, double x, double y) {
  if (!m.active) return std::nullopt;
  const double w = m.w(x, y);
  if (!(w > 0)) return std::nullopt;
  const Vec3 p{m.px(x, y) / w, m.py(x, y) / w, m.pz(x, y) / w};
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return std::nullopt;
  return p;
}

std::optional<Vec3> crossing_at(const CrossingMap& m, double x, double y) {
  if (!m.active || !(m.w(x, y) > 0) || !(m.side(x, y) >= 0)) return std::nullopt;
  const double qw = m.qw(x, y);
  if (!(qw > 0)) return std::nullopt;
  const Vec3 q{m.qx(x, y) / qw, m.qy(x, y) / qw, 0};
  if (!std::isfinite(q[0]) || !std::isfinite(q[1])) return std::nullopt;
  return q;
}

std::vector<Affine> crossing_conditions(const CrossingMap& m, const Roi& box) {
  std::vector<Affine> c{m.w, m.side};
  if (!box.empty()) {
    c.push_back(m.qx - double(box.x1) * m.qw);
    c.push_back(double(box.x2) * m.qw - m.qx);
    c.push_back(m.qy - double(box.y1) * m.qw);
    c.push_back(double(box.y2) * m.qw - m.qy);
  }
  return c;
}

std::vector<Point2> clip_polygon(const std::vector<Point2>& poly, const Affine& f) {
  std::vector<Point2> out;
  const size_t n = poly.size();
  out.reserve(n + 1);
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = poly[i];
    const Point2& b = poly[(i + 1) % n];
    const double fa = f(a.x, a.y), fb = f(b.x, b.y);
    if (fa >= 0) out.push_back(a);
    if ((fa >= 0) != (fb >= 0)) {
      const double t = fa / (fa - fb);
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

std::vector<Point2> polygon_of(const Roi& r) {
  return {{double(r.x1), double(r.y1)}, {double(r.x2), double(r.y1)}, {double(r.x2), double(r.y2)},
          {double(r.x1), double(r.y2)}};
}

bool row_interval(const std::vector<Affine>& conditions, double y, double& lo, double& hi) {
  for (const Affine& f : conditions) {
    const double c = f.c + f.b * y;  // f = c + a x on this row
    if (f.a > 0)
      lo = std::max(lo, -c / f.a);
    else if (f.a < 0)
      hi = std::min(hi, -c / f.a);
    else if (c < 0)
      return false;
    if (!(lo <= hi)) return false;
  }
  return true;
}

}  // namespace celfx::shadow
