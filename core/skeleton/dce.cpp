// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/dce.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace celfx::skeleton {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// l1 l2 / (l1 + l2), the length factor of eq. 3-10 (0 for two empty sides).
double length_factor(const Vec2& u, const Vec2& v, const Vec2& w, double scale) {
  const double l1 = (v - u).norm() / scale, l2 = (w - v).norm() / scale;
  return l1 + l2 > 0 ? l1 * l2 / (l1 + l2) : 0.0;
}

}  // namespace

double dce_relevance(const Vec2& u, const Vec2& v, const Vec2& w, double length_scale) {
  const Vec2 a = v - u, b = w - v;
  // Turning angle: 0 for going straight on, pi for turning back.
  const double beta = std::atan2(std::abs(cross(a, b)), a.dot(b));
  return beta * length_factor(u, v, w, length_scale);
}

DceResult discrete_curve_evolution(const Polyline& points, bool closed, const DceParams& params) {
  DceResult r;
  const int n = int(points.size());
  const int floor_count = std::max(params.min_vertices, closed ? 3 : 2);
  if (n <= floor_count) {
    for (int i = 0; i < n; ++i) r.kept.push_back(i);
    return r;
  }
  double scale = 0;
  for (int i = 0; i + 1 < n; ++i) scale += (points[size_t(i + 1)] - points[size_t(i)]).norm();
  if (closed) scale += (points.front() - points.back()).norm();
  if (!(scale > 0)) scale = 1;

  std::vector<int> prev(static_cast<size_t>(n)), next(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    prev[size_t(i)] = (i + n - 1) % n;
    next[size_t(i)] = (i + 1) % n;
  }
  std::vector<char> alive(static_cast<size_t>(n), 1);
  auto removable = [&](int i) { return closed || (i != 0 && i != n - 1); };

  // Orientation of the closed polygon, for the convexity rule: a vertex is
  // reflex when it turns against the polygon's winding.
  double area2 = 0;
  if (closed)
    for (int i = 0; i < n; ++i) area2 += cross(points[size_t(i)], points[size_t(next[size_t(i)])]);
  const double winding = area2 >= 0 ? 1.0 : -1.0;
  auto is_reflex = [&](int i) {
    const Vec2& u = points[size_t(prev[size_t(i)])];
    const Vec2& v = points[size_t(i)];
    const Vec2& w = points[size_t(next[size_t(i)])];
    return winding * cross(v - u, w - v) < 0;
  };
  std::vector<char> reflex(static_cast<size_t>(n), 0);
  int nreflex = 0;
  if (closed)
    for (int i = 0; i < n; ++i) nreflex += (reflex[size_t(i)] = is_reflex(i) ? 1 : 0);

  using Key = std::tuple<double, double, int>;
  std::vector<Key> key(static_cast<size_t>(n));
  std::set<Key> queue;
  auto make_key = [&](int i) {
    const Vec2& u = points[size_t(prev[size_t(i)])];
    const Vec2& v = points[size_t(i)];
    const Vec2& w = points[size_t(next[size_t(i)])];
    return Key(dce_relevance(u, v, w, scale), length_factor(u, v, w, scale), i);
  };
  for (int i = 0; i < n; ++i)
    if (removable(i)) queue.insert(key[size_t(i)] = make_key(i));

  int count = n;
  while (count > floor_count && !queue.empty()) {
    // Convex, and no collinear vertex left to drop: done (the thesis' rule).
    if (closed && params.stop_when_convex && nreflex == 0 && std::get<0>(*queue.begin()) > 0) break;
    const Key top = *queue.begin();
    queue.erase(queue.begin());
    const int v = std::get<2>(top);
    r.removal_order.push_back(v);
    r.removal_relevance.push_back(std::get<0>(top));
    alive[size_t(v)] = 0;
    --count;
    if (closed) nreflex -= reflex[size_t(v)];
    const int p = prev[size_t(v)], q = next[size_t(v)];
    next[size_t(p)] = q;
    prev[size_t(q)] = p;
    for (int j : {p, q}) {
      if (closed) {
        nreflex -= reflex[size_t(j)];
        nreflex += (reflex[size_t(j)] = is_reflex(j) ? 1 : 0);
      }
      if (!removable(j)) continue;
      queue.erase(key[size_t(j)]);
      queue.insert(key[size_t(j)] = make_key(j));
    }
  }
  for (int i = 0; i < n; ++i)
    if (alive[size_t(i)]) r.kept.push_back(i);
  return r;
}

}  // namespace celfx::skeleton
