// SPDX-License-Identifier: Apache-2.0
#pragma once
// Geometric multigrid for the masked, variable-coefficient 5-point systems
// of AutoShade's vector inpainting (thesis §4.1.32) and surface
// reconstruction: every linear solve of the module is one of them.
//
// The operator, on a GridShape (grid.h):
//     (A u)_i = shift_i u_i + sum over 4-neighbours j of w_ij (u_i - u_j)
// with link weights w_ij >= 0 (`east`: link (x,y)-(x+1,y); `north`: link
// (x,y)-(x,y+1)) and shift_i >= 0. A link of weight 0 cuts the grid, so one
// operator holds every region of a frame side by side, each with natural
// (Neumann) boundary conditions along its edge: a region is a "masked
// domain" and no value crosses into another region. A pixel with no link and
// no shift is inactive; its value stays 0. With shift = 0 on a region A is
// the Neumann Laplacian there, singular with the constants as null space;
// the solvers accept that when the right-hand side sums to zero over the
// region (as a divergence does), and then return a solution of some mean.
//
// Numerics (why these choices):
//  - Coarsening by 2x2 cells (a dimension of 1 is not halved). The coarse
//    operator is built from the fine one, not rediscretised, so it follows
//    any mask exactly: a coarse link weighs half the sum of the fine links
//    that cross it and a coarse shift is the sum of its children's. With
//    piecewise-constant prolongation P and restriction R = P^T this is the
//    scaling under which the coarse problem reproduces smooth fine errors
//    (the plain Galerkin P^T A P would be twice too stiff, halving every
//    coarse correction).
//  - Smoothing: red-black Gauss-Seidel, pre-smoothing red then black and
//    post-smoothing black then red, so the V-cycle is a symmetric operator.
//    Each colour updates independently of itself, so any row split gives
//    the same bits.
//  - The V-cycle is used as the preconditioner of conjugate gradients
//    (MG-PCG): piecewise-constant transfers on masked domains make plain
//    V-cycles converge at a rate that depends on the mask's shape (thin
//    regions, pixels that merge across regions on coarse levels); CG removes
//    that dependence and makes the iteration count nearly independent of the
//    grid size (tested on an analytic Poisson problem).
//  - Operator coefficients in float; CG's unknowns and residuals in double
//    (a float unknown limits the relative residual of a Poisson problem to
//    ~1e-7 n^2, 1e-2 at n = 1024, so no useful tolerance could be met); the
//    V-cycle's own arrays in float: it only preconditions, and half the
//    bytes is half the time of a bandwidth-bound sweep.
//    Inner products are summed per fixed block of rows (deterministic).
//  - Stopping rule: relative residual ||f - A u||_2 / ||f||_2 <= tolerance,
//    or the iteration limit.
//  - Work arrays (the V-cycle's and CG's) belong to the Multigrid and are
//    reused by every solve: one Multigrid is used by one thread at a time
//    (its solves are parallel inside, over rows).

#include <functional>
#include <vector>

#include "core/autoshade/grid.h"

namespace celfx::autoshade {

struct LinkOperator {
  GridShape shape;
  std::vector<float> east;   ///< weight of link (x,y)-(x+1,y); 0 on the last column
  std::vector<float> north;  ///< weight of link (x,y)-(x,y+1); 0 on the last row
  std::vector<float> shift;  ///< diagonal term >= 0

  /// All links 0 and shift 0 on `shape`.
  explicit LinkOperator(GridShape s = {})
      : shape(s), east(s.size(), 0.0f), north(s.size(), 0.0f), shift(s.size(), 0.0f) {}
};

/// Per row y, the active pixels (a link or a shift) lie in [begin[y], end[y])
/// (begin = end when none): the stencil loops visit only that span, so a
/// region's bounding box costs about its area within its rows' extents.
struct RowSpans {
  std::vector<int> begin, end;
};
RowSpans row_spans(const LinkOperator& a);

/// The Neumann Laplacian of the regions in `labels` (kNoRegion outside any):
/// links of weight 1 between 4-neighbours of the same region, shift 0.
LinkOperator region_laplacian(GridShape shape, const std::vector<int32_t>& labels);

/// out = A u.
void apply_operator(const LinkOperator& a, const std::vector<double>& u, std::vector<double>& out, int nthreads);

struct SolveReport {
  int iterations = 0;              ///< CG iterations (one V-cycle each)
  double relative_residual = 0.0;  ///< ||f - A u|| / ||f|| reached (0 when f = 0)
  bool converged = false;
};

/// The level hierarchy of one operator, built once and reused for any number
/// of right-hand sides.
class Multigrid {
 public:
  struct Options {
    int smoothing_sweeps = 1;  ///< red-black sweeps before and after each coarse correction
    int coarsest_size = 4;     ///< stop coarsening when both sides are at most this
    int coarsest_sweeps = 24;  ///< symmetric Gauss-Seidel sweeps on the coarsest level
  };

  Multigrid() = default;
  Multigrid(LinkOperator fine, Options options);
  explicit Multigrid(LinkOperator fine) : Multigrid(std::move(fine), Options{}) {}

  const LinkOperator& fine() const { return levels_.front().op; }
  int levels() const { return int(levels_.size()); }

  /// Solves A u = f by MG-preconditioned CG from the initial guess in `u`
  /// (resized to the grid and zeroed when its size is wrong). Stops at
  /// `tolerance` (relative residual) or after `max_iterations`; `aborted`, if
  /// set, is polled once per iteration and stops the solve (report not
  /// converged).
  SolveReport solve(std::vector<double>& u, const std::vector<double>& f, double tolerance, int max_iterations,
                    int nthreads, const std::function<bool()>& aborted = {}) const;

  /// Plain V-cycles in correction form (u += V(f - A u), no CG) from the
  /// guess in `u`, same stopping rule; for tests of the cycle's own rate.
  SolveReport solve_vcycles(std::vector<double>& u, const std::vector<double>& f, double tolerance,
                            int max_iterations, int nthreads) const;

  /// `sweeps` symmetric red-black Gauss-Seidel sweeps on A u = f (fine level)
  /// from the guess in u: enough for a well-conditioned operator (a shift
  /// comparable to the link weights), no coarse grids needed.
  void relax(std::vector<double>& u, const std::vector<double>& f, int sweeps, int nthreads) const;

  /// z = one V-cycle applied to r from a zero guess (the preconditioner).
  void vcycle(std::vector<double>& z, const std::vector<double>& r, int nthreads) const;

 private:
  struct Level {
    LinkOperator op;
    std::vector<float> inv_diag;  ///< 1 / (shift + sum of links), 0 when inactive
    RowSpans spans;               ///< active span of each row
    mutable std::vector<float> u, f, r;  ///< the V-cycle's work (float: it is a preconditioner)
  };
  /// vcycle, returning r.z (summed per reduction block) from the same pass.
  double precondition(std::vector<double>& z, const std::vector<double>& r, int nthreads) const;
  void cycle(size_t level, int nthreads) const;
  void smooth(const Level& lv, std::vector<float>& u, const std::vector<float>& f, int colour, int nthreads) const;

  std::vector<Level> levels_;
  Options options_;
  /// CG's vectors (residual, preconditioned residual, direction, A p), kept
  /// between solves: an outer iteration calls solve many times on one
  /// operator, and fresh vectors cost a page fault and a memset per page.
  mutable std::vector<double> r_, z_, p_, q_;
};

}  // namespace celfx::autoshade
