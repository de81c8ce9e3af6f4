// SPDX-License-Identifier: Apache-2.0
#include "core/deform/lock_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace celfx::deform {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

std::vector<Vec2> resample_closed(const std::vector<Vec2>& poly, double spacing) {
  const size_t n = poly.size();
  double total = 0;
  for (size_t i = 0; i < n; ++i) total += (poly[(i + 1) % n] - poly[i]).norm();
  const int count = std::max(3, int(std::lround(total / spacing)));
  const double step = total / count;
  std::vector<Vec2> out;
  size_t seg = 0;
  double seg_start = 0;
  for (int k = 0; k < count; ++k) {
    const double s = k * step;
    while (seg + 1 < n && seg_start + (poly[(seg + 1) % n] - poly[seg]).norm() < s) {
      seg_start += (poly[(seg + 1) % n] - poly[seg]).norm();
      ++seg;
    }
    const Vec2& a = poly[seg];
    const Vec2& b = poly[(seg + 1) % n];
    const double len = (b - a).norm();
    out.push_back(len > 0 ? a + std::clamp((s - seg_start) / len, 0.0, 1.0) * (b - a) : a);
  }
  return out;
}

namespace {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

}  // namespace

bool inside_polygon(const std::vector<Vec2>& polygon, const Vec2& p) {
  bool in = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

Status build_lock_mesh(LockMesh& mesh, const std::vector<Vec2>& contour, const std::vector<Vec2>& joints,
                       const LockMeshParams& params) {
  mesh = LockMesh{};
  if (contour.size() < 3) return Status::bad_input("build_lock_mesh: the contour needs 3 or more points");
  if (!(params.spacing > 0)) return Status::bad_param("build_lock_mesh: spacing must be > 0");
  for (size_t j = 0; j < joints.size(); ++j)
    if (!inside_polygon(contour, joints[j]))
      return Status::bad_input("build_lock_mesh: joint " + std::to_string(j) + " lies outside the contour");

  const std::vector<Vec2> boundary = resample_closed(contour, params.spacing);
  double xmin = boundary[0].x(), xmax = xmin, ymin = boundary[0].y(), ymax = ymin;
  for (const Vec2& p : boundary) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  // Points, deduplicated: a point within a tenth of the spacing of one
  // already there is the same vertex.
  const double merge = 0.1 * params.spacing;
  auto find_near = [&](const Vec2& p) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
      if ((mesh.vertices[i] - p).norm() < merge) return int(i);
    return -1;
  };
  for (const Vec2& j : joints) {
    const int found = find_near(j);
    if (found >= 0) {
      mesh.handles.push_back(found);
    } else {
      mesh.handles.push_back(int(mesh.vertices.size()));
      mesh.vertices.push_back(j);
    }
  }
  for (const Vec2& p : boundary) {
    const int found = find_near(p);
    if (found >= 0) {
      mesh.contour.push_back(found);
    } else {
      mesh.contour.push_back(int(mesh.vertices.size()));
      mesh.vertices.push_back(p);
    }
  }
  const double keep_off = 0.5 * params.spacing;
  for (double y = ymin + 0.5 * params.spacing; y < ymax; y += params.spacing) {
    for (double x = xmin + 0.5 * params.spacing; x < xmax; x += params.spacing) {
      const Vec2 p(x, y);
      if (!inside_polygon(boundary, p)) continue;
      bool clear = true;
      for (size_t i = 0; i < boundary.size() && clear; ++i)
        clear = distance_to_segment(p, boundary[i], boundary[(i + 1) % boundary.size()]) >= keep_off;
      for (const Vec2& j : joints) clear = clear && (p - j).norm() >= keep_off;
      if (clear) mesh.vertices.push_back(p);
    }
  }

  // Delaunay triangulation; cv::Subdiv2D stores the float points it was
  // given, so its triangles map back to our vertices by their coordinates.
  const float pad = float(4 * params.spacing);
  cv::Subdiv2D subdiv(cv::Rect2f(float(xmin) - pad, float(ymin) - pad, float(xmax - xmin) + 2 * pad,
                                  float(ymax - ymin) + 2 * pad));
  std::map<std::pair<float, float>, int> index;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const cv::Point2f p(float(mesh.vertices[i].x()), float(mesh.vertices[i].y()));
    index.emplace(std::make_pair(p.x, p.y), int(i));
    subdiv.insert(p);
  }
  std::vector<cv::Vec6f> tris;
  subdiv.getTriangleList(tris);
  for (const cv::Vec6f& t : tris) {
    std::array<int, 3> v{};
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const auto it = index.find(std::make_pair(t[2 * k], t[2 * k + 1]));
      ok = it != index.end();
      if (ok) v[size_t(k)] = it->second;
    }
    if (!ok) continue;  // a triangle on Subdiv2D's outer virtual vertices
    const Vec2& a = mesh.vertices[size_t(v[0])];
    const Vec2& b = mesh.vertices[size_t(v[1])];
    const Vec2& c = mesh.vertices[size_t(v[2])];
    const double area2 = cross(b - a, c - a);
    if (std::abs(area2) < 1e-9 * params.spacing * params.spacing) continue;
    if (!inside_polygon(boundary, (a + b + c) / 3.0)) continue;
    if (area2 < 0) std::swap(v[1], v[2]);
    mesh.triangles.push_back(v);
  }
  // A deterministic order, whatever Subdiv2D's.
  for (auto& t : mesh.triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(mesh.triangles.begin(), mesh.triangles.end());
  if (mesh.triangles.empty()) return Status::bad_input("build_lock_mesh: no triangle lies inside the contour");

  // Vertices no triangle uses (a grid or contour point whose triangles all
  // fell outside) would leave the ARAP system singular: drop them, except
  // the handles, which the solve does not include anyway.
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[size_t(v)] = 1;
  for (int h : mesh.handles) used[size_t(h)] = 1;
  std::vector<int> remap(mesh.vertices.size(), -1);
  std::vector<Vec2> kept;
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (used[i]) {
      remap[i] = int(kept.size());
      kept.push_back(mesh.vertices[i]);
    }
  mesh.vertices = std::move(kept);
  for (auto& t : mesh.triangles)
    for (int& v : t) v = remap[size_t(v)];
  for (int& h : mesh.handles) h = remap[size_t(h)];
  std::vector<int> contour_kept;
  for (int c : mesh.contour)
    if (remap[size_t(c)] >= 0) contour_kept.push_back(remap[size_t(c)]);
  mesh.contour = std::move(contour_kept);
  return Status::ok();
}

}  // namespace celfx::deform
