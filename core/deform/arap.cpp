// SPDX-License-Identifier: Apache-2.0
#include "core/deform/arap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

namespace celfx::deform {

namespace {

// Cotangent weights below this (relative to 1, the weight of a right
// isosceles pair) are raised to it.
constexpr double kMinWeight = 1e-3;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double cot_at(const Vec2& apex, const Vec2& b, const Vec2& c) {
  const Vec2 u = b - apex, v = c - apex;
  return u.dot(v) / std::max(std::abs(cross(u, v)), 1e-300);
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

Eigen::Matrix2d rotation(double angle) {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

}  // namespace

Status ArapDeformer::init(const LockMesh& mesh) {
  mesh_ = mesh;
  const int n = int(mesh.vertices.size());
  if (mesh.handles.empty()) return Status::bad_input("ArapDeformer: the mesh has no handle");
  // Cotangent weights, summed per edge over its (one or two) triangles.
  std::map<std::pair<int, int>, double> w;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)], c = t[size_t((k + 2) % 3)];
      const double half_cot = 0.5 * cot_at(mesh.vertices[size_t(a)], mesh.vertices[size_t(b)], mesh.vertices[size_t(c)]);
      w[std::make_pair(std::min(b, c), std::max(b, c))] += half_cot;
    }
  }
  neighbours_.assign(size_t(n), {});
  for (const auto& [e, wij] : w) {
    const double ww = std::max(wij, kMinWeight);
    neighbours_[size_t(e.first)].push_back({e.second, ww});
    neighbours_[size_t(e.second)].push_back({e.first, ww});
  }
  handle_slot_.assign(size_t(n), -1);
  for (size_t k = 0; k < mesh.handles.size(); ++k) handle_slot_[size_t(mesh.handles[k])] = int(k);
  unknown_.assign(size_t(n), -1);
  free_.clear();
  for (int i = 0; i < n; ++i)
    if (handle_slot_[size_t(i)] < 0) {
      unknown_[size_t(i)] = int(free_.size());
      free_.push_back(i);
    }
  // L restricted to the free vertices.
  std::vector<Eigen::Triplet<double>> trip;
  for (int f = 0; f < int(free_.size()); ++f) {
    const int i = free_[size_t(f)];
    double diag = 0;
    for (const auto& [j, wij] : neighbours_[size_t(i)]) {
      diag += wij;
      if (unknown_[size_t(j)] >= 0) trip.emplace_back(f, unknown_[size_t(j)], -wij);
    }
    trip.emplace_back(f, f, diag);
  }
  Eigen::SparseMatrix<double> L(Eigen::Index(free_.size()), Eigen::Index(free_.size()));
  L.setFromTriplets(trip.begin(), trip.end());
  if (!free_.empty()) {
    solver_.compute(L);
    if (solver_.info() != Eigen::Success)
      return Status::bad_input("ArapDeformer: the mesh has free vertices not connected to any handle");
  }
  // The rest link nearest each vertex, for the initial guess.
  nearest_link_.assign(size_t(n), 0);
  const size_t links = mesh.handles.size() > 1 ? mesh.handles.size() - 1 : 0;
  for (int i = 0; i < n && links > 0; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < links; ++k) {
      const double d = distance_to_segment(mesh.vertices[size_t(i)], mesh.vertices[size_t(mesh.handles[k])],
                                           mesh.vertices[size_t(mesh.handles[k + 1])]);
      if (d < best) {
        best = d;
        nearest_link_[size_t(i)] = int(k);
      }
    }
  }
  return Status::ok();
}

Status ArapDeformer::deform(std::vector<Vec2>& out, const std::vector<Vec2>& handles, const ArapParams& params) const {
  if (handles.size() != mesh_.handles.size())
    return Status::bad_input("ArapDeformer::deform: " + std::to_string(handles.size()) + " handle positions for " +
                             std::to_string(mesh_.handles.size()) + " handles");
  const std::vector<Vec2>& rest = mesh_.vertices;
  const size_t n = rest.size();
  // Initial guess: the rigid motion of the nearest link (a lone handle
  // translates everything).
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (handles.size() == 1) {
      out[i] = rest[i] + handles[0] - rest[size_t(mesh_.handles[0])];
      continue;
    }
    const size_t k = size_t(nearest_link_[i]);
    const Vec2& a = rest[size_t(mesh_.handles[k])];
    const Vec2 e = rest[size_t(mesh_.handles[k + 1])] - a;
    const Vec2 e2 = handles[k + 1] - handles[k];
    const double angle = std::atan2(cross(e, e2), e.dot(e2));
    out[i] = handles[k] + rotation(angle) * (rest[i] - a);
  }
  for (size_t k = 0; k < handles.size(); ++k) out[size_t(mesh_.handles[k])] = handles[k];
  if (free_.empty()) return Status::ok();

  std::vector<Eigen::Matrix2d> R(n);
  Eigen::MatrixX2d b(Eigen::Index(free_.size()), 2);
  for (int it = 0; it < params.iterations; ++it) {
    // Local step: the best rotation of each vertex's fan.
    for (size_t i = 0; i < n; ++i) {
      Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
      for (const auto& [j, wij] : neighbours_[i])
        S += wij * (rest[i] - rest[size_t(j)]) * (out[i] - out[size_t(j)]).transpose();
      R[i] = rotation(std::atan2(S(0, 1) - S(1, 0), S(0, 0) + S(1, 1)));
    }
    // Global step: L p' = b, handles on the right.
    for (size_t f = 0; f < free_.size(); ++f) {
      const size_t i = size_t(free_[f]);
      Vec2 bi = Vec2::Zero();
      for (const auto& [j, wij] : neighbours_[i]) {
        bi += 0.5 * wij * (R[i] + R[size_t(j)]) * (rest[i] - rest[size_t(j)]);
        if (unknown_[size_t(j)] < 0) bi += wij * out[size_t(j)];
      }
      b.row(Eigen::Index(f)) = bi.transpose();
    }
    const Eigen::MatrixX2d x = solver_.solve(b);
    for (size_t f = 0; f < free_.size(); ++f) out[size_t(free_[f])] = x.row(Eigen::Index(f)).transpose();
  }
  return Status::ok();
}

}  // namespace celfx::deform
