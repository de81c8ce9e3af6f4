// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/regions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "core/image/components.h"

namespace celfx::autoshade {

std::vector<float> line_strength(ConstImageView lines, LinesFrom from) {
  const Roi b = lines.bounds();
  const GridShape s{b.width(), b.height()};
  std::vector<float> out(s.size(), 0.0f);
  const int nch = lines.nchannels();
  if (from == LinesFrom::Auto) {
    // Transparency anywhere means the line art is drawn on alpha.
    from = LinesFrom::Luminance;
    if (nch == 2 || nch >= 4)
      for (int y = b.y1; y < b.y2 && from == LinesFrom::Luminance; ++y)
        for (int x = b.x1; x < b.x2; ++x)
          if (lines.pixel(x, y)[nch - 1] < 1.0f) {
            from = LinesFrom::Alpha;
            break;
          }
  }
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float* p = lines.pixel(x, y);
      float v;
      if (from == LinesFrom::Alpha) {
        v = p[nch - 1];
      } else {
        const float lum = nch >= 3 ? 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] : p[0];
        // Dark on light; a transparent pixel of an RGBA image is no line.
        v = 1.0f - lum;
        if (nch == 2 || nch >= 4) v *= p[nch - 1];
      }
      out[s.index(x - b.x1, y - b.y1)] = std::clamp(v, 0.0f, 1.0f);
    }
  return out;
}

Regions find_regions(ConstImageView flats, const std::vector<uint8_t>& line, float tolerance, int min_pixels,
                     float alpha_threshold) {
  const Roi b = flats.bounds();
  Regions r;
  r.shape = GridShape{b.width(), b.height()};
  const GridShape s = r.shape;
  const int nch = flats.nchannels();
  auto colour = [&](size_t i) { return flats.pixel(b.x1 + int(i % size_t(s.width)), b.y1 + int(i / size_t(s.width))); };
  std::vector<uint8_t> drawn(s.size(), 0), paint(s.size(), 0);
  for (size_t i = 0; i < s.size(); ++i) {
    const bool opaque = nch < 4 || colour(i)[3] >= alpha_threshold;
    paint[i] = opaque && !line[i];
    drawn[i] = opaque || line[i];
  }

  // Flood fill from each unlabelled paint pixel in scan order: the seed's
  // colour is the reference of its component.
  std::vector<int32_t> comp;
  std::vector<int> comp_size;
  label_components(
      comp, s.width, s.height, Connectivity::Four, [&](size_t i) { return paint[i] != 0; },
      [&](size_t seed, size_t j) {
        const float *ref = colour(seed), *c = colour(j);
        return !(std::abs(c[0] - ref[0]) > tolerance || std::abs(c[1] - ref[1]) > tolerance ||
                 std::abs(c[2] - ref[2]) > tolerance);
      },
      [&](int, const std::vector<size_t>& cells) { comp_size.push_back(int(cells.size())); });
  static_assert(kNoRegion == -1, "label_components marks a cell in no component with -1");

  // A component is a region when it has min_pixels and a core: a pixel
  // whose 3x3 neighbourhood is all its own. The antialiased rim between two
  // flats can be long, but is never 3 pixels thick.
  std::vector<uint8_t> has_core(comp_size.size(), 0);
  for (int y = 1; y + 1 < s.height; ++y)
    for (int x = 1; x + 1 < s.width; ++x) {
      const int32_t c = comp[s.index(x, y)];
      if (c == kNoRegion || has_core[size_t(c)]) continue;
      bool core = true;
      for (int ny = y - 1; ny <= y + 1 && core; ++ny)
        for (int nx = x - 1; nx <= x + 1; ++nx)
          if (comp[s.index(nx, ny)] != c) {
            core = false;
            break;
          }
      has_core[size_t(c)] = core;
    }
  // Kept components renumbered in scan order of their seeds.
  std::vector<int32_t> renumber(comp_size.size(), kNoRegion);
  for (size_t c = 0; c < comp_size.size(); ++c)
    if (comp_size[c] >= std::max(1, min_pixels) && has_core[c]) renumber[c] = r.count++;
  r.labels.assign(s.size(), kNoRegion);
  std::vector<size_t> queue;
  queue.reserve(s.size());
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (size_t i = 0; i < s.size(); ++i)
    if (comp[i] != kNoRegion && renumber[size_t(comp[i])] != kNoRegion) {
      r.labels[i] = renumber[size_t(comp[i])];
      queue.push_back(i);
    }

  // Line pixels and small components join the nearest region: one
  // breadth-first pass from every region pixel at once.
  for (size_t head = 0; head < queue.size(); ++head) {
    const size_t i = queue[head];
    const int x = int(i % size_t(s.width)), y = int(i / size_t(s.width));
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!s.contains(nx, ny)) continue;
      const size_t j = s.index(nx, ny);
      if (!drawn[j] || r.labels[j] != kNoRegion) continue;
      r.labels[j] = r.labels[i];
      queue.push_back(j);
    }
  }
  return r;
}

Regions merge_unstroked_regions(const Regions& regions, const std::vector<uint8_t>& line, int min_open) {
  const GridShape s = regions.shape;
  const std::vector<int32_t>& label = regions.labels;
  // Shared boundary per pair of regions (a < b): {pairs, unstroked pairs}.
  std::map<std::pair<int32_t, int32_t>, std::pair<int64_t, int64_t>> shared;
  auto visit = [&](size_t i, size_t j) {
    const int32_t a = label[i], b = label[j];
    if (a == kNoRegion || b == kNoRegion || a == b) return;
    auto& e = shared[{std::min(a, b), std::max(a, b)}];
    ++e.first;
    e.second += !line[i] && !line[j];
  };
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = s.index(x, y);
      if (x + 1 < s.width) visit(i, i + 1);
      if (y + 1 < s.height) visit(i, i + size_t(s.width));
    }
  std::vector<int32_t> parent(size_t(std::max(regions.count, 0)));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int32_t r) {
    while (parent[size_t(r)] != r) r = parent[size_t(r)] = parent[size_t(parent[size_t(r)])];
    return r;
  };
  for (const auto& [ab, n] : shared)
    if (n.second >= min_open && 2 * n.second >= n.first) {
      const int32_t ra = find(ab.first), rb = find(ab.second);
      if (ra != rb) parent[size_t(std::max(ra, rb))] = std::min(ra, rb);
    }
  Regions out;
  out.shape = s;
  out.labels.assign(s.size(), kNoRegion);
  std::vector<int32_t> renumber(parent.size(), kNoRegion);
  for (size_t i = 0; i < s.size(); ++i) {
    if (label[i] == kNoRegion) continue;
    int32_t& r = renumber[size_t(find(label[i]))];
    if (r == kNoRegion) r = out.count++;
    out.labels[i] = r;
  }
  return out;
}

}  // namespace celfx::autoshade
