// SPDX-License-Identifier: Apache-2.0
#include "core/deform/warp.h"

#include <algorithm>
#include <cmath>

namespace celfx::deform {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Premultiplied RGBA of `img` at canonical point p, bilinear, zero outside.
void sample(const Image& img, const Vec2& p, float out[4]) {
  const double sx = p.x() - 0.5, sy = p.y() - 0.5;
  const double fx0 = std::floor(sx), fy0 = std::floor(sy);
  const int x0 = int(fx0), y0 = int(fy0);
  const double fx = sx - fx0, fy = sy - fy0;
  const Roi& b = img.bounds();
  double acc[4] = {0, 0, 0, 0};
  const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const int xs[4] = {x0, x0 + 1, x0, x0 + 1}, ys[4] = {y0, y0, y0 + 1, y0 + 1};
  for (int k = 0; k < 4; ++k) {
    if (w[k] == 0 || !b.contains(xs[k], ys[k])) continue;
    const float* s = img.pixel(xs[k], ys[k]);
    for (int c = 0; c < 4; ++c) acc[c] += w[k] * double(s[c]);
  }
  for (int c = 0; c < 4; ++c) out[c] = float(acc[c]);
}

}  // namespace

Roi warped_box(const std::vector<Vec2>& deformed, const Roi& window) {
  double bx1 = 1e300, by1 = 1e300, bx2 = -1e300, by2 = -1e300;
  for (const Vec2& v : deformed) bx1 = std::min(bx1, v.x()), by1 = std::min(by1, v.y()), bx2 = std::max(bx2, v.x()), by2 = std::max(by2, v.y());
  return roi_intersection(window, Roi(int(std::floor(bx1)) - 1, int(std::floor(by1)) - 1, int(std::ceil(bx2)) + 1,
                                      int(std::ceil(by2)) + 1));
}

void warp_mesh(std::vector<float>& buf, std::vector<char>& written, const LockMesh& mesh,
               const std::vector<Vec2>& deformed, const Image& src, const Roi& box) {
  const size_t w = size_t(box.width());
  buf.assign(size_t(box.npixels()) * 4, 0.0f);
  written.assign(size_t(box.npixels()), 0);
  for (const auto& t : mesh.triangles) {
    const Vec2 &d0 = deformed[size_t(t[0])], &d1 = deformed[size_t(t[1])], &d2 = deformed[size_t(t[2])];
    const Vec2 &r0 = mesh.vertices[size_t(t[0])], &r1 = mesh.vertices[size_t(t[1])], &r2 = mesh.vertices[size_t(t[2])];
    const double area = cross(d1 - d0, d2 - d0);
    if (std::abs(area) < 1e-12) continue;
    const double minx = std::min({d0.x(), d1.x(), d2.x()}), maxx = std::max({d0.x(), d1.x(), d2.x()});
    const double miny = std::min({d0.y(), d1.y(), d2.y()}), maxy = std::max({d0.y(), d1.y(), d2.y()});
    const int x1 = std::max(box.x1, int(std::floor(minx - 0.5))), x2 = std::min(box.x2 - 1, int(std::ceil(maxx - 0.5)));
    const int y1 = std::max(box.y1, int(std::floor(miny - 0.5))), y2 = std::min(box.y2 - 1, int(std::ceil(maxy - 0.5)));
    for (int y = y1; y <= y2; ++y)
      for (int x = x1; x <= x2; ++x) {
        const size_t o = size_t(y - box.y1) * w + size_t(x - box.x1);
        if (written[o]) continue;
        const Vec2 c(x + 0.5, y + 0.5);
        const double w0 = cross(d2 - d1, c - d1) / area, w1 = cross(d0 - d2, c - d2) / area;
        const double w2 = 1.0 - w0 - w1;
        constexpr double eps = -1e-9;
        if (w0 < eps || w1 < eps || w2 < eps) continue;
        sample(src, w0 * r0 + w1 * r1 + w2 * r2, &buf[o * 4]);
        written[o] = 1;
      }
  }
}

}  // namespace celfx::deform
