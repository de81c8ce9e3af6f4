// SPDX-License-Identifier: Apache-2.0
#pragma once
// As-rigid-as-possible deformation in 2D (Sorkine & Alexa 2007, "As-Rigid-
// As-Possible Surface Modeling", on a planar mesh): the free vertices p'
// minimise
//
//   E = sum_i sum_{j in N(i)} w_ij |(p'_i - p'_j) - R_i (p_i - p_j)|^2
//
// over positions p' and per-vertex rotations R_i, with the handles fixed.
// Local step: R_i is the rotation of angle atan2(S01 - S10, S00 + S11) for
// S_i = sum_j w_ij e_ij e'_ij^T (e the rest edge, e' the current one), the
// 2D closed form of the SVD fit. Global step: L p' = b with L the weighted
// graph Laplacian and b_i = sum_j w_ij / 2 (R_i + R_j)(p_i - p_j), the
// handles moved to the right-hand side. L restricted to the free vertices
// never changes, so it is factorised once (Eigen's SimplicialLDLT) and every
// iteration of every frame is two back-substitutions.
//
// Weights: the cotangent weights w_ij = (cot a + cot b) / 2 clamped below
// at a small positive floor (obtuse Delaunay pairs can make them negative,
// which would make L indefinite). Initial guess: each vertex carried
// rigidly by the handle segment (link) nearest to it at rest — a pure
// function of the handles, so a frame never depends on the frames before.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "core/deform/lock_mesh.h"
#include "core/status.h"

namespace celfx::deform {

struct ArapParams {
  int iterations = 8;  ///< local/global iterations per deformation
};

class ArapDeformer {
 public:
  /// Precomputes the weights and factorises the system for `mesh` (whose
  /// handles are the constrained vertices; >= 1). Fails on a mesh whose
  /// free vertices are not all connected to a handle.
  Status init(const LockMesh& mesh);

  /// All vertex positions for handles moved to `handles` (one per
  /// mesh.handles, in order); handles land exactly. Thread-safe: const, no
  /// shared scratch.
  Status deform(std::vector<Vec2>& out, const std::vector<Vec2>& handles, const ArapParams& params = {}) const;

  const LockMesh& mesh() const { return mesh_; }
  int free_vertex_count() const { return int(free_.size()); }

 private:
  LockMesh mesh_;
  std::vector<std::vector<std::pair<int, double>>> neighbours_;  ///< (j, w_ij) per vertex
  std::vector<int> free_;        ///< vertex of each free unknown
  std::vector<int> unknown_;     ///< unknown of each vertex, -1 for handles
  std::vector<int> handle_slot_;  ///< index into handles of each vertex, -1 for free
  std::vector<int> nearest_link_;  ///< rest link (handle pair k, k+1) nearest each vertex
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace celfx::deform
