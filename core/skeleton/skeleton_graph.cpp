// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace celfx::skeleton {

std::vector<int> skeleton_neighbours(const CellSet& cells, int width, int height, int c) {
  const int i = c % width, j = c / width;
  auto on = [&](int a, int b) {
    return a >= 0 && b >= 0 && a < width && b < height && cells[size_t(b) * size_t(width) + size_t(a)] != 0;
  };
  std::vector<int> out;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      if ((di == 0 && dj == 0) || !on(i + di, j + dj)) continue;
      // A diagonal neighbour reached through a shared 4-neighbour already is
      // not a neighbour of its own.
      if (di != 0 && dj != 0 && (on(i + di, j) || on(i, j + dj))) continue;
      out.push_back((j + dj) * width + (i + di));
    }
  return out;
}

std::vector<int> end_branch(const CellSet& cells, int width, int height, int end, bool* reaches_junction) {
  if (reaches_junction) *reaches_junction = false;
  std::vector<int> branch;
  if (skeleton_neighbours(cells, width, height, end).size() != 1) return branch;
  int prev = -1, cur = end;
  while (true) {
    const std::vector<int> nb = skeleton_neighbours(cells, width, height, cur);
    if (nb.size() >= 3) {
      if (reaches_junction) *reaches_junction = true;
      break;
    }
    branch.push_back(cur);
    int next = -1;
    for (int q : nb)
      if (q != prev) next = q;
    if (next < 0 || next == end) break;  // the other end of a path
    prev = cur;
    cur = next;
  }
  return branch;
}

std::vector<Polyline> trace_branches(const CellSet& cells, const MaskGrid& grid) {
  const int w = grid.width, h = grid.height;
  const int n = w * h;
  std::vector<int> degree(static_cast<size_t>(n), 0);
  for (int c = 0; c < n; ++c)
    if (cells[size_t(c)]) degree[size_t(c)] = int(skeleton_neighbours(cells, w, h, c).size());
  auto centre = [&](int c) { return grid.centre(c % w, c / w); };
  // An edge (a, b) is walked once: remember it by its ordered pair.
  std::vector<std::pair<int, int>> used;
  auto is_used = [&](int a, int b) {
    const std::pair<int, int> e(std::min(a, b), std::max(a, b));
    return std::binary_search(used.begin(), used.end(), e);
  };
  auto mark = [&](int a, int b) {
    const std::pair<int, int> e(std::min(a, b), std::max(a, b));
    used.insert(std::lower_bound(used.begin(), used.end(), e), e);
  };
  std::vector<Polyline> out;
  auto walk = [&](int start, int first) {
    Polyline line{centre(start)};
    int prev = start, cur = first;
    mark(prev, cur);
    while (true) {
      line.push_back(centre(cur));
      if (degree[size_t(cur)] != 2 || cur == start) break;
      int next = -1;
      for (int q : skeleton_neighbours(cells, w, h, cur))
        if (q != prev && !is_used(cur, q)) next = q;
      if (next < 0) break;
      mark(cur, next);
      prev = cur;
      cur = next;
    }
    out.push_back(std::move(line));
  };
  for (int c = 0; c < n; ++c) {
    if (!cells[size_t(c)] || degree[size_t(c)] == 2) continue;
    if (degree[size_t(c)] == 0) {
      out.push_back(Polyline{centre(c)});
      continue;
    }
    for (int q : skeleton_neighbours(cells, w, h, c))
      if (!is_used(c, q)) walk(c, q);
  }
  // Cycles made only of degree-2 cells.
  for (int c = 0; c < n; ++c) {
    if (!cells[size_t(c)] || degree[size_t(c)] != 2) continue;
    for (int q : skeleton_neighbours(cells, w, h, c))
      if (!is_used(c, q)) walk(c, q);
  }
  return out;
}

namespace {

// Dijkstra over m-adjacency from `source`; returns distances and parents.
void dijkstra(const CellSet& cells, int w, int h, int source, std::vector<double>& dist, std::vector<int>& parent) {
  const size_t n = cells.size();
  dist.assign(n, std::numeric_limits<double>::infinity());
  parent.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[size_t(source)] = 0;
  q.push({0.0, source});
  while (!q.empty()) {
    const auto [d, c] = q.top();
    q.pop();
    if (d > dist[size_t(c)]) continue;
    for (int nb : skeleton_neighbours(cells, w, h, c)) {
      const bool diagonal = (nb % w != c % w) && (nb / w != c / w);
      const double nd = d + (diagonal ? std::sqrt(2.0) : 1.0);
      if (nd < dist[size_t(nb)]) {
        dist[size_t(nb)] = nd;
        parent[size_t(nb)] = c;
        q.push({nd, nb});
      }
    }
  }
}

// The reachable cell farthest from the source, preferring ends; first index
// on ties.
int farthest(const CellSet& cells, int w, int h, const std::vector<double>& dist) {
  int best = -1;
  double best_d = -1;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!cells[c] || !std::isfinite(dist[c])) continue;
    if (skeleton_neighbours(cells, w, h, int(c)).size() > 1) continue;
    if (dist[c] > best_d) {
      best_d = dist[c];
      best = int(c);
    }
  }
  return best;
}

}  // namespace

std::vector<int> longest_path(const CellSet& cells, int width, int height) {
  int start = -1;
  for (size_t c = 0; c < cells.size() && start < 0; ++c)
    if (cells[c]) start = int(c);
  if (start < 0) return {};
  std::vector<double> dist;
  std::vector<int> parent;
  dijkstra(cells, width, height, start, dist, parent);
  int a = farthest(cells, width, height, dist);
  if (a < 0) a = start;  // a cycle without ends: start anywhere
  dijkstra(cells, width, height, a, dist, parent);
  int b = farthest(cells, width, height, dist);
  if (b < 0) {
    // No end: the farthest cell of any kind.
    double best_d = -1;
    for (size_t c = 0; c < cells.size(); ++c)
      if (cells[c] && std::isfinite(dist[c]) && dist[c] > best_d) {
        best_d = dist[c];
        b = int(c);
      }
  }
  std::vector<int> path;
  for (int c = b; c >= 0; c = parent[size_t(c)]) path.push_back(c);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace celfx::skeleton
