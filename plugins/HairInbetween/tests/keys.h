// SPDX-License-Identifier: Apache-2.0
#pragma once
// Drawn keys for HairInbetween's tests: tapered locks hanging from a head
// line, an outline darker than the fill, 4x4 supersampled, premultiplied
// RGBA, in a 160x144 frame (canonical: y up, the head at the top).
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/image/image.h"

namespace hair_test {

struct Strand {
  Eigen::Vector2d root;
  double angle = 0;  ///< from straight down, positive towards +x, radians
  double bend = 0;   ///< added over the length
  double length = 90;
  double width = 13;  ///< at the root; 0 draws a 1 px line
};

inline std::shared_ptr<celfx::Image> draw_keys(const std::vector<Strand>& strands, int w = 160, int h = 144) {
  auto img = std::make_shared<celfx::Image>(celfx::Roi(0, 0, w, h), 4);
  constexpr int ss = 4;
  for (const Strand& s : strands) {
    std::vector<Eigen::Vector2d> c;
    std::vector<double> r;
    Eigen::Vector2d p = s.root;
    const int n = 120;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      c.push_back(p);
      r.push_back(s.width > 0 ? 0.5 * s.width * (1 - t) + 0.3 : 0.5);
      const double a = s.angle + s.bend * t;
      p += (s.length / n) * Eigen::Vector2d(std::sin(a), -std::cos(a));
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float cov = 0, line = 0;
        // The pixel centre first: far outside, or deep inside (no outline),
        // needs no supersampling.
        const Eigen::Vector2d pc(x + 0.5, y + 0.5);
        double rc = 1e9;
        for (size_t k = 0; k < c.size(); ++k) rc = std::min(rc, (pc - c[k]).norm() - r[k]);
        if (rc > 1.0) continue;
        if (rc < -2.8) {
          cov = ss * ss;
        } else
        for (int j = 0; j < ss; ++j)
          for (int i = 0; i < ss; ++i) {
            const Eigen::Vector2d q(x + (i + 0.5) / ss, y + (j + 0.5) / ss);
            double rel = 1e9;
            for (size_t k = 0; k < c.size(); ++k) rel = std::min(rel, (q - c[k]).norm() - r[k]);
            if (rel <= 0) {
              cov += 1;
              if (rel > -1.6) line += 1;
            }
          }
        if (cov == 0) continue;
        const float a = cov / (ss * ss), l = line / cov;
        float* px = img->pixel(x, y);
        const float rgb[3] = {0.45f + (0.08f - 0.45f) * l, 0.25f + (0.04f - 0.25f) * l, 0.12f + (0.03f - 0.12f) * l};
        // Over what is there (strands do not overlap in these keys).
        for (int k = 0; k < 3; ++k) px[k] = rgb[k] * a + px[k] * (1 - a);
        px[3] = a + px[3] * (1 - a);
      }
  }
  return img;
}

inline std::vector<Strand> hanging() { return {{{58, 130}, 0.1, -0.25}, {{104, 130}, -0.05, 0.3}}; }
inline std::vector<Strand> blown() { return {{{58, 130}, 0.75, -0.3, 86}, {{104, 130}, 0.7, -0.2, 86}}; }

}  // namespace hair_test
