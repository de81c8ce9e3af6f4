// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/hair_strokes.h"

#include <algorithm>
#include <cmath>

#include "core/image/components.h"
#include "core/skeleton/skeleton.h"

namespace celfx::autoshade {

StrokeSet trace_hair_locks(ConstImageView hair, int tangent_window, int min_pixels) {
  StrokeSet set;
  const Roi b = hair.bounds();
  const GridShape s{b.width(), b.height()};
  const int ch = hair.nchannels() - 1;
  std::vector<uint8_t> in(s.size(), 0);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) in[s.index(x, y)] = hair.pixel(b.x1 + x, b.y1 + y)[ch] >= 0.5f;

  // Locks: 8-connected components, in scan order of their first pixel.
  std::vector<int32_t> lock;
  label_components(lock, s.width, s.height, Connectivity::Eight, [&](size_t i) { return in[i] != 0; },
                   [&](int id, const std::vector<size_t>& members) {
    if (int(members.size()) < min_pixels) return;
    int x0 = s.width, y0 = s.height, x1 = -1, y1 = -1;
    for (size_t i : members) {
      const int x = int(i % size_t(s.width)), y = int(i / size_t(s.width));
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    // The lock alone, on its bounding box, in canonical coordinates.
    Image mask(Roi(b.x1 + x0, b.y1 + y0, b.x1 + x1 + 1, b.y1 + y1 + 1), 1);
    for (size_t i : members) {
      const int x = int(i % size_t(s.width)), y = int(i / size_t(s.width));
      mask.pixel(b.x1 + x, b.y1 + y)[0] = 1.0f;
    }
    skeleton::Skeleton sk;
    if (!skeleton::extract_skeleton(sk, mask.cview(), 0) || sk.trunk.size() < 2) return;
    // Every branch of the pruned skeleton (a spiky cap drawn as one matte
    // has one branch per spike), each on the pixels it crosses (its points
    // are about a pixel apart), pointing from its end deeper in the lock
    // (farther from the contour: the root side) to its end nearer the
    // contour (the tip): hair falls toward its tips.
    auto depth = [&](const skeleton::Vec2& q) {
      double best = 1e300;
      for (const skeleton::Vec2& c : sk.contour) best = std::min(best, (c - q).squaredNorm());
      return best;
    };
    for (skeleton::Polyline br : sk.branches.empty() ? std::vector<skeleton::Polyline>{sk.trunk} : sk.branches) {
      if (br.size() < 2) continue;
      if (depth(br.front()) < depth(br.back())) std::reverse(br.begin(), br.end());
      Stroke st;
      std::vector<skeleton::Vec2> at;
      for (const skeleton::Vec2& p : br) {
        const int x = int(std::floor(p.x())) - b.x1, y = int(std::floor(p.y())) - b.y1;
        if (!s.contains(x, y) || lock[s.index(x, y)] != id) continue;
        if (!st.points.empty() && st.points.back()[0] == x && st.points.back()[1] == y) continue;
        st.points.push_back({x, y});
        at.push_back(p);
      }
      const int n = int(st.points.size());
      if (n < 2) continue;
      st.arc.assign(size_t(n), 0.0f);
      st.tangents.resize(size_t(n));
      const int w = std::max(1, tangent_window);
      for (int k = 0; k < n; ++k) {
        if (k > 0) st.arc[size_t(k)] = st.arc[size_t(k - 1)] + float((at[size_t(k)] - at[size_t(k - 1)]).norm());
        const skeleton::Vec2 d = at[size_t(std::min(n - 1, k + w))] - at[size_t(std::max(0, k - w))];
        const double len = d.norm();
        st.tangents[size_t(k)] = len > 0 ? std::array<float, 2>{float(d.x() / len), float(d.y() / len)}
                                         : std::array<float, 2>{1.0f, 0.0f};
      }
      st.kind = StrokeKind::Open;
      set.strokes.push_back(std::move(st));
    }
  });
  return set;
}

}  // namespace celfx::autoshade
