// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/strokes.h"

#include <algorithm>
#include <cmath>

#include "core/image/components.h"

namespace celfx::autoshade {
namespace {

// The 8 neighbours in cyclic order, starting north (y + 1) and turning
// clockwise: N, NE, E, SE, S, SW, W, NW.
constexpr int kRingX[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kRingY[8] = {1, 1, 0, -1, -1, -1, 0, 1};
// Neighbour visiting order when tracing: the 4-neighbours first, so a walk
// never cuts a corner it could follow.
constexpr int kTraceOrder[8] = {0, 2, 4, 6, 1, 3, 5, 7};

struct Ring {
  uint8_t v[8];
  int count() const {
    int n = 0;
    for (uint8_t b : v) n += b;
    return n;
  }
};

Ring ring_at(const GridShape& s, const std::vector<uint8_t>& m, int x, int y) {
  Ring r{};
  for (int k = 0; k < 8; ++k) {
    const int nx = x + kRingX[k], ny = y + kRingY[k];
    r.v[k] = s.contains(nx, ny) && m[s.index(nx, ny)] ? 1 : 0;
  }
  return r;
}

// Number of 8-connected groups the set neighbours of a pixel form without
// the pixel itself (two ring pixels touch when their offsets differ by at
// most 1 in x and y).
int ring_groups(const Ring& r) {
  int group[8];
  for (int& g : group) g = -1;
  int groups = 0;
  for (int k = 0; k < 8; ++k) {
    if (!r.v[k] || group[k] >= 0) continue;
    int stack[8], top = 0;
    stack[top++] = k;
    group[k] = groups;
    while (top) {
      const int a = stack[--top];
      for (int b = 0; b < 8; ++b)
        if (r.v[b] && group[b] < 0 && std::abs(kRingX[a] - kRingX[b]) <= 1 && std::abs(kRingY[a] - kRingY[b]) <= 1) {
          group[b] = groups;
          stack[top++] = b;
        }
    }
    ++groups;
  }
  return groups;
}

}  // namespace

std::vector<uint8_t> thin_centrelines(GridShape s, std::vector<uint8_t> m) {
  for (auto& v : m) v = v ? 1 : 0;
  std::vector<size_t> active;
  for (size_t i = 0; i < s.size(); ++i)
    if (m[i]) active.push_back(i);
  // Zhang-Suen (1984), ring P2..P9 = N, NE, E, SE, S, SW, W, NW.
  std::vector<size_t> remove;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (size_t i : active) {
        if (!m[i]) continue;
        const int x = int(i % size_t(s.width)), y = int(i / size_t(s.width));
        const Ring r = ring_at(s, m, x, y);
        const int b = r.count();
        if (b < 2 || b > 6) continue;
        int a = 0;
        for (int k = 0; k < 8; ++k) a += (!r.v[k] && r.v[(k + 1) % 8]);
        if (a != 1) continue;
        const uint8_t n = r.v[0], e = r.v[2], so = r.v[4], w = r.v[6];
        if (pass == 0 ? (n && e && so) || (e && so && w) : (n && e && w) || (n && so && w)) continue;
        remove.push_back(i);
      }
      for (size_t i : remove) m[i] = 0;
      changed = changed || !remove.empty();
    }
    active.erase(std::remove_if(active.begin(), active.end(), [&](size_t i) { return !m[i]; }), active.end());
  }
  // Corners of 4-connected staircases: a pixel with exactly two 4-neighbours
  // at a right angle whose removal keeps its neighbours connected.
  for (size_t i : active) {
    const int x = int(i % size_t(s.width)), y = int(i / size_t(s.width));
    const Ring r = ring_at(s, m, x, y);
    const int orth = r.v[0] + r.v[2] + r.v[4] + r.v[6];
    const bool right_angle = orth == 2 && !(r.v[0] && r.v[4]) && !(r.v[2] && r.v[6]);
    if (right_angle && ring_groups(r) == 1) m[i] = 0;
  }
  return m;
}

StrokeSet trace_stroke_centrelines(GridShape s, const std::vector<uint8_t>& skel, int window) {
  StrokeSet set;
  std::vector<uint8_t> degree(s.size(), 0);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      if (skel[s.index(x, y)]) degree[s.index(x, y)] = uint8_t(ring_at(s, skel, x, y).count());
  auto is_node = [&](size_t i) { return skel[i] && degree[i] != 2; };

  // Junction clusters: 8-connected groups of pixels with 3+ neighbours.
  std::vector<int32_t> junction;
  label_components(junction, s.width, s.height, Connectivity::Eight,
                   [&](size_t i) { return skel[i] && degree[i] >= 3; }, [](int, const std::vector<size_t>&) {});

  std::vector<uint8_t> visited(s.size(), 0);
  auto xy = [&](size_t i) { return std::array<int, 2>{int(i % size_t(s.width)), int(i / size_t(s.width))}; };
  auto finish = [&](std::vector<size_t>& chain, bool closed) {
    if (chain.size() < 2) return;
    Stroke st;
    for (size_t i : chain) st.points.push_back(xy(i));
    st.start_junction = closed ? -1 : junction[chain.front()];
    st.end_junction = closed ? -1 : junction[chain.back()];
    if (!closed && st.start_junction >= 0 && st.start_junction == st.end_junction && chain.size() < 4) return;
    st.kind = closed ? StrokeKind::Closed
                     : (st.start_junction >= 0 || st.end_junction >= 0 ? StrokeKind::Connected : StrokeKind::Open);
    const int n = int(st.points.size());
    st.arc.resize(size_t(n), 0.0f);
    for (int k = 1; k < n; ++k)
      st.arc[size_t(k)] = st.arc[size_t(k - 1)] + float(std::hypot(st.points[size_t(k)][0] - st.points[size_t(k - 1)][0],
                                                                   st.points[size_t(k)][1] - st.points[size_t(k - 1)][1]));
    st.tangents.resize(size_t(n));
    const int w = std::max(1, window);
    auto at = [&](int k) -> const std::array<int, 2>& {
      return st.points[size_t(closed ? ((k % n) + n) % n : std::clamp(k, 0, n - 1))];
    };
    for (int k = 0; k < n; ++k) {
      // Centroid of the w points ahead minus that of the w points behind
      // (the point itself counts on both sides at an open end): averaging
      // the pixel positions cancels most of the staircase.
      double fx = 0, fy = 0, bx = 0, by = 0;
      for (int j = 1; j <= w; ++j) {
        const auto& f = at(closed ? k + j : std::min(k + j, n - 1));
        const auto& b = at(closed ? k - j : std::max(k - j, 0));
        fx += f[0], fy += f[1], bx += b[0], by += b[1];
      }
      float tx = float(fx - bx), ty = float(fy - by);
      const float len = std::hypot(tx, ty);
      if (len > 0) {
        tx /= len;
        ty /= len;
      } else {
        tx = 1;
        ty = 0;
      }
      st.tangents[size_t(k)] = {tx, ty};
    }
    set.strokes.push_back(std::move(st));
  };

  // The first neighbour of `cur`, in trace order, that `accept` takes;
  // SIZE_MAX when none does.
  auto first_neighbour = [&](size_t cur, const auto& accept) {
    const auto [cx, cy] = xy(cur);
    for (int jj = 0; jj < 8; ++jj) {
      const int j = kTraceOrder[jj];
      const int mx = cx + kRingX[j], my = cy + kRingY[j];
      if (!s.contains(mx, my)) continue;
      const size_t c = s.index(mx, my);
      if (accept(c)) return c;
    }
    return SIZE_MAX;
  };

  // Strokes that start at a node (an end or a junction).
  std::vector<size_t> chain;
  for (size_t start = 0; start < s.size(); ++start) {
    if (!is_node(start)) continue;
    const auto [sx, sy] = xy(start);
    for (int kk = 0; kk < 8; ++kk) {
      const int k = kTraceOrder[kk];
      const int nx = sx + kRingX[k], ny = sy + kRingY[k];
      if (!s.contains(nx, ny)) continue;
      const size_t q = s.index(nx, ny);
      if (!skel[q]) continue;
      if (is_node(q)) {
        // Two nodes side by side: a stroke of two points, once, unless both
        // belong to one junction.
        const bool same = junction[q] >= 0 && junction[q] == junction[start];
        if (!same && q > start) {
          chain.assign({start, q});
          finish(chain, false);
        }
        continue;
      }
      if (visited[q]) continue;
      chain.assign({start, q});
      visited[q] = 1;
      size_t prev = start, cur = q;
      while (true) {
        const auto [cx, cy] = xy(cur);
        const size_t next = first_neighbour(cur, [&](size_t c) {
          return skel[c] && c != prev && c != start && (is_node(c) || !visited[c]);
        });
        if (next == SIZE_MAX) {
          // Back at the start node (a loop through one junction) or a dead end.
          const int dxs = std::abs(cx - sx), dys = std::abs(cy - sy);
          if (dxs <= 1 && dys <= 1 && chain.size() > 2) chain.push_back(start);
          break;
        }
        chain.push_back(next);
        if (is_node(next)) break;
        visited[next] = 1;
        prev = cur;
        cur = next;
      }
      finish(chain, false);
    }
  }
  // Loops without a node: closed strokes.
  for (size_t start = 0; start < s.size(); ++start) {
    if (!skel[start] || visited[start] || is_node(start)) continue;
    chain.assign(1, start);
    visited[start] = 1;
    size_t prev = SIZE_MAX, cur = start;
    while (true) {
      const size_t next = first_neighbour(cur, [&](size_t c) { return skel[c] && c != prev && !visited[c]; });
      if (next == SIZE_MAX) break;
      chain.push_back(next);
      visited[next] = 1;
      prev = cur;
      cur = next;
    }
    finish(chain, chain.size() >= 3);
  }
  return set;
}

void find_t_junctions(StrokeSet& set) {
  set.t_junctions.clear();
  struct End {
    int stroke;
    bool at_start;
  };
  int njunctions = 0;
  for (const Stroke& st : set.strokes) njunctions = std::max({njunctions, st.start_junction + 1, st.end_junction + 1});
  std::vector<std::vector<End>> ends(static_cast<size_t>(njunctions));
  for (int i = 0; i < int(set.strokes.size()); ++i) {
    const Stroke& st = set.strokes[size_t(i)];
    if (st.start_junction >= 0) ends[size_t(st.start_junction)].push_back({i, true});
    if (st.end_junction >= 0) ends[size_t(st.end_junction)].push_back({i, false});
  }
  const float opposite = -std::cos(35.0f * 3.14159265f / 180.0f);
  for (const auto& e : ends) {
    if (e.size() != 3) continue;
    // Direction of each end, from the junction into its stroke.
    std::array<float, 2> dir[3];
    for (int k = 0; k < 3; ++k) {
      const Stroke& st = set.strokes[size_t(e[size_t(k)].stroke)];
      const int n = int(st.points.size()), steps = std::min(6, n - 1);
      const auto& p0 = e[size_t(k)].at_start ? st.points.front() : st.points.back();
      const auto& p1 = e[size_t(k)].at_start ? st.points[size_t(steps)] : st.points[size_t(n - 1 - steps)];
      const float dx = float(p1[0] - p0[0]), dy = float(p1[1] - p0[1]), len = std::hypot(dx, dy);
      dir[k] = len > 0 ? std::array<float, 2>{dx / len, dy / len} : std::array<float, 2>{0, 0};
    }
    int best = -1;
    float best_dot = opposite;
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const float d = dir[a][0] * dir[b][0] + dir[a][1] * dir[b][1];
      if (d < best_dot) {
        best_dot = d;
        best = k;
      }
    }
    if (best < 0) continue;
    TJunction t;
    const End& stem = e[size_t(best)];
    const Stroke& st = set.strokes[size_t(stem.stroke)];
    t.at = stem.at_start ? st.points.front() : st.points.back();
    t.stem = stem.stroke;
    t.stem_starts_here = stem.at_start;
    t.bar[0] = e[size_t((best + 1) % 3)].stroke;
    t.bar[1] = e[size_t((best + 2) % 3)].stroke;
    set.t_junctions.push_back(t);
  }
}

StrokePointMap map_nearest_stroke_points(GridShape s, const StrokeSet& set, int radius) {
  StrokePointMap map;
  map.stroke.assign(s.size(), -1);
  map.point.assign(s.size(), -1);
  std::vector<int16_t> dist(s.size(), -1);
  std::vector<size_t> queue;
  for (int k = 0; k < int(set.strokes.size()); ++k) {
    const Stroke& st = set.strokes[size_t(k)];
    for (int p = 0; p < int(st.points.size()); ++p) {
      const size_t i = s.index(st.points[size_t(p)][0], st.points[size_t(p)][1]);
      if (map.stroke[i] >= 0) continue;
      map.stroke[i] = k;
      map.point[i] = p;
      dist[i] = 0;
      queue.push_back(i);
    }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const size_t i = queue[head];
    if (dist[i] >= radius) continue;
    const int x = int(i % size_t(s.width)), y = int(i / size_t(s.width));
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kRingX[k], ny = y + kRingY[k];
      if (!s.contains(nx, ny)) continue;
      const size_t j = s.index(nx, ny);
      if (dist[j] >= 0) continue;
      dist[j] = int16_t(dist[i] + 1);
      map.stroke[j] = map.stroke[i];
      map.point[j] = map.point[i];
      queue.push_back(j);
    }
  }
  return map;
}

}  // namespace celfx::autoshade
