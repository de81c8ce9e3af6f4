// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/gpu/light_space.h"

#include <algorithm>
#include <cmath>

namespace celfx::shadow::gpu {
namespace {

/// Row-major 4x4 in, column-major float out.
Mat4 to_gl(const double (&r)[4][4]) {
  Mat4 m{};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[size_t(col * 4 + row)] = float(r[row][col]);
  return m;
}

}  // namespace

ViewModel view_model(const Scene& scene, const Roi& image) {
  ViewModel v;
  const Camera& c = scene.camera;
  const double e = radians(c.elevation_deg);
  v.dir = {0.0, -std::sin(e), std::cos(e)};
  const std::optional<Vec3> eye = eye_position(c, double(image.height()));
  v.ortho = !eye;
  if (eye) v.eye = *eye;
  v.ground = plane_of_ground(scene.ground);
  v.lateral = scene.ground.lateral;
  return v;
}

LightSpace light_space(const Light& light, const Plane& ground, const Roi& box) {
  LightSpace ls;
  if (box.empty()) {
    ls.why = "empty caster";
    return ls;
  }
  const double w = box.width(), h = box.height();
  // NDC x, y of a billboard point (u, v): 2 (u - x1) / w - 1.
  const double ax = 2.0 / w, bx = -2.0 * box.x1 / w - 1.0;
  const double ay = 2.0 / h, by = -2.0 * box.y1 / h - 1.0;
  if (!casts_from_billboard(light)) {
    ls.why = "light in the billboard plane, or without a finite position or direction";
    return ls;
  }
  ls.lights_ground = lights_side(light, ground);
  double r[4][4] = {};
  if (light.kind == LightKind::Point) {
    const Vec3& L = light.position;
    ls.homogeneous = {float(L[0]), float(L[1]), float(L[2]), 1.0f};
    // Light view depth along the axis from the light towards the billboard:
    // dep = s (z - Lz), the billboard at dep_b = |Lz|. A point projects onto
    // the billboard at u = Lx + (x - Lx) dep_b / dep; clip.w = dep.
    const double s = L[2] < 0 ? 1.0 : -1.0, dep_b = std::abs(L[2]);
    // clip.x = ax dep_b (x - Lx) + (ax Lx + bx) dep
    r[0][0] = ax * dep_b;
    r[0][2] = (ax * L[0] + bx) * s;
    r[0][3] = -ax * dep_b * L[0] - (ax * L[0] + bx) * s * L[2];
    r[1][1] = ay * dep_b;
    r[1][2] = (ay * L[1] + by) * s;
    r[1][3] = -ay * dep_b * L[1] - (ay * L[1] + by) * s * L[2];
    // clip.z = dep - dep_b: NDC depth 1 - dep_b / dep, 0 on the billboard,
    // -1 at half way to the light (the near plane), 1 at infinity.
    r[2][2] = s;
    r[2][3] = -s * L[2] - dep_b;
    r[3][2] = s;
    r[3][3] = -s * L[2];
    // A receiver within 0.01 pixel of the billboard counts as lit.
    ls.depth_bias = float(1.0 - dep_b / (dep_b + 0.01));
  } else {
    const Vec3 D = (1.0 / norm(light.position)) * light.position;
    ls.homogeneous = {float(-D[0]), float(-D[1]), float(-D[2]), 0.0f};
    // Oblique orthographic: a point projects along D onto the billboard at
    // (x - z Dx/Dz, y - z Dy/Dz); its depth is the distance t = z / Dz it has
    // travelled past the billboard (NDC depth t / T).
    const double T = 4.0 * (w + h);
    r[0][0] = ax;
    r[0][2] = -ax * D[0] / D[2];
    r[0][3] = bx;
    r[1][1] = ay;
    r[1][2] = -ay * D[1] / D[2];
    r[1][3] = by;
    r[2][2] = 1.0 / (D[2] * T);
    r[3][3] = 1.0;
    ls.depth_bias = float(0.01 / T);
  }
  ls.clip_from_world = to_gl(r);
  ls.active = true;
  return ls;
}

MapSize shadow_map_size(int w, int h, int max_texture, double scale, double max_texels) {
  MapSize m;
  if (w <= 0 || h <= 0 || max_texture <= 0) return m;
  double s = scale;
  s = std::min(s, double(max_texture) / w);
  s = std::min(s, double(max_texture) / h);
  s = std::min(s, std::sqrt(max_texels / (double(w) * double(h))));
  m.width = std::clamp(int(std::lround(w * s)), 1, max_texture);
  m.height = std::clamp(int(std::lround(h * s)), 1, max_texture);
  return m;
}

Roi alpha_support(ConstImageView alpha, int channel) {
  if (!alpha.valid() || channel < 0 || channel >= alpha.nchannels()) return Roi();
  const Roi& b = alpha.bounds();
  int x1 = b.x2, y1 = b.y2, x2 = b.x1, y2 = b.y1;
  for (int y = b.y1; y < b.y2; ++y) {
    const float* p = alpha.pixel(b.x1, y) + channel;
    for (int x = b.x1; x < b.x2; ++x, p += alpha.nchannels()) {
      if (clean_alpha(*p) > 0.0f) {  // NaN and inf read as 0 (shadow.h)
        x1 = std::min(x1, x);
        x2 = std::max(x2, x + 1);
        y1 = std::min(y1, y);
        y2 = std::max(y2, y + 1);
      }
    }
  }
  return x2 > x1 ? Roi(x1, y1, x2, y2) : Roi();
}

std::array<double, 4> transform(const Mat4& m, const Vec3& p) {
  std::array<double, 4> out{};
  for (int row = 0; row < 4; ++row)
    out[size_t(row)] = m[size_t(row)] * p[0] + m[size_t(4 + row)] * p[1] + m[size_t(8 + row)] * p[2] +
                       m[size_t(12 + row)];
  return out;
}

}  // namespace celfx::shadow::gpu
