// SPDX-License-Identifier: Apache-2.0
#include "reference_shadow.h"

#include <cmath>

namespace celfx::shadow::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double d) { return d * kPi / 180.0; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

double bilinear(ConstImageView img, int c, double x, double y) {
  const double sx = x - 0.5, sy = y - 0.5;
  const double fx0 = std::floor(sx), fy0 = std::floor(sy);
  const int x0 = int(fx0), y0 = int(fy0);
  const double fx = sx - fx0, fy = sy - fy0;
  auto a = [&](int i, int j) {
    const double v = img.sample(i, j, c);  // non-finite reads as 0, clamped to [0, 1]
    return std::isfinite(v) && v > 0 ? std::min(v, 1.0) : 0.0;
  };
  return (1 - fy) * ((1 - fx) * a(x0, y0) + fx * a(x0 + 1, y0)) + fy * ((1 - fx) * a(x0, y0 + 1) + fx * a(x0 + 1, y0 + 1));
}

Image reference_shadow(ConstImageView caster, const Scene& scene, const Roi& roi) {
  Image out(roi, 1);
  const int ch = caster.nchannels() - 1;
  const double e = rad(scene.camera.elevation_deg);
  const Vec3 view{0, -std::sin(e), std::cos(e)};
  const bool ortho = !(scene.camera.fov_deg > 0);
  Vec3 eye{0, 0, 0};
  if (!ortho) {
    double dist = scene.camera.distance;
    if (!(dist > 0)) dist = 0.5 * caster.height() / std::tan(0.5 * rad(scene.camera.fov_deg));
    eye = {scene.camera.centre_x, scene.camera.centre_y + dist * std::sin(e), -dist * std::cos(e)};
  }
  const double g = rad(scene.ground.gradient_deg), r = rad(scene.ground.rotation_deg);
  const Vec3 n{-std::sin(r) * std::cos(g), std::cos(r) * std::cos(g), -std::sin(g)};
  const Vec3 p0{scene.ground.pivot_x, scene.ground.level, 0};
  for (int y = roi.y1; y < roi.y2; ++y)
    for (int x = roi.x1; x < roi.x2; ++x) {
      const Vec3 o{x + 0.5, y + 0.5, 0};
      const Vec3 d = ortho ? view : Vec3{o[0] - eye[0], o[1] - eye[1], o[2] - eye[2]};
      Vec3 pn = n, pp = p0;  // receiving plane: normal (to the lit side) and a point
      for (const ObjectPlane& ob : scene.objects)
        if (ob.matte.sample(x, y, ob.channel) > 0.5f) {
          pn = {0, 0, -1};
          pp = {0, 0, ob.depth};
          break;
        }
      const double den = dot(pn, d);
      if (den == 0) continue;
      const double t = (dot(pn, pp) - dot(pn, o)) / den;
      if (!std::isfinite(t) || (!ortho && t <= -1)) continue;
      Vec3 P{o[0] + t * d[0] - scene.ground.lateral, o[1] + t * d[1], o[2] + t * d[2]};
      double sum = 0;
      for (const Light& l : scene.lights) {
        double qx = 0, qy = 0;
        if (l.kind == LightKind::Point) {
          const Vec3& L = l.position;
          if (std::abs(L[2]) <= 1e-9 || dot(pn, L) - dot(pn, pp) <= 0) continue;
          const double s = P[2] / (P[2] - L[2]);  // P + s (L - P) has z = 0
          if (!(s > 0 && s < 1)) continue;
          qx = P[0] + s * (L[0] - P[0]);
          qy = P[1] + s * (L[1] - P[1]);
        } else {
          const Vec3& D = l.position;
          if (std::abs(D[2]) <= 1e-9 * std::sqrt(dot(D, D)) || dot(pn, D) >= 0) continue;
          const double tt = P[2] / D[2];  // distance travelled past the billboard
          if (!(tt > 0)) continue;
          qx = P[0] - tt * D[0];
          qy = P[1] - tt * D[1];
        }
        sum += bilinear(caster, ch, qx, qy);
      }
      if (!scene.lights.empty()) out.pixel(x, y)[0] = float(sum / double(scene.lights.size()));
    }
  return out;
}

}  // namespace celfx::shadow::testing
