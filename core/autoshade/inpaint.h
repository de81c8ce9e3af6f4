// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 3: dense vectors from the initial ones (§4.1.32), per region.
//
// Discrete energy on the pixels of each region (links between 4-neighbours
// of one region, w = eta / 2 on Gamma, 0 elsewhere):
//     E(n) = sum over links |n_i - n_j|^2 + sum_i w_i |n_i - n*_i|^2
// (the H1 term of eqs. 4.1/4.2 and their fidelity term). Region edges are
// free (natural boundary conditions); regions never interact.
//
// inpaint_h1 — eq. 4.1: min E. Each component solves (L + w) n = w n*, one
// MG-PCG solve each (multigrid.h).
//
// inpaint_divergence_free — eq. 4.2: min E subject to div t = 0,
// t = (n2, -n1), i.e. curl n = 0. On a simply connected region this is
// n = grad phi (surface.h); we impose n = grad phi on every region, which on
// a region with holes also excludes a circulation around them — a field no
// height could have, and a height is what the surface step needs.
// Augmented Lagrangian (the method the thesis names, [88]) for
// min E(n) s.t. n = grad phi, in scaled form with penalty rho, multiplier u:
//     n   <- argmin E(n) + rho |n - grad phi + u|^2
//            : (L + w + rho) n = w n* + rho (grad phi - u), per component,
//              `n_sweeps` symmetric Gauss-Seidel sweeps from the last n
//              (the shift rho keeps this operator well conditioned);
//     phi <- argmin |n + u - grad phi|^2
//            : one Poisson problem, at most `projection_iterations` MG-PCG
//              iterations warm-started from the last phi;
//     u   <- u + n - grad phi.
// The returned field is grad phi, so it is curl-free to rounding (the
// discrete curl of a centred gradient is 0 inside a region), and phi is the
// height's potential. Plain ALM needs O(region size) iterations to carry
// the constraint across a region (its smooth modes contract by 1 - lambda /
// rho per iteration), so it runs coarse to fine (nested iteration): the
// problem is restricted to a pyramid of 2x2 cells (region = majority of the
// children, w summed, n* w-weighted), solved on the coarsest level, and
// each level's (n, u, phi) is prolonged to the next as its initial guess,
// where only the modes of that scale are left to converge. Prolongation is
// bilinear within a region (a fine pixel takes 9/16, 3/16, 3/16, 1/16 of
// the four nearest coarse cells of its own region, renormalised; phi also
// doubles, being in pixel units), and each finer level first refits phi to
// the prolonged n + u, so that grad phi starts smooth: piecewise-constant
// prolongation turned the coarse potential into steps, whose gradient the
// finest level then spent its iterations undoing (on the Morevna head at
// the node's fidelity of 20 the energy at the iteration cap was 3285; the
// coarse-to-fine start brings it to 2178 for the same CPU time).
// Inexact inner steps (inexact ALM): each n-step is `n_sweeps` (1)
// symmetric Gauss-Seidel sweep from the last n and each phi-step
// `projection_iterations` (1) MG-PCG iteration from the last phi; the outer
// iteration corrects what they leave (two projection iterations gave the
// same energy to 1e-4 for 30% more time).
// Stopping rule, per level: the primal residual |n - grad phi| / |grad phi|
// and the relative change of grad phi per iteration (the scaled dual
// residual of ALM) both at most `constraint_tolerance` (2e-3), or the
// level's cap: `max_outer` on the finest level, `max_outer_coarse` on the
// coarser ones (cheap: a quarter of the next level's pixels each), and
// max(max_outer, 10 max_outer_coarse) on the coarsest (a few cells across;
// a region that small has no other level) and on a finest level of at most
// 64 x 64 pixels (a small region: its iterations cost nothing next to a
// large one's). Both conditions are needed: a
// large rho meets the primal one in few iterations at an energy far from
// the minimum. The result is reported with its residual and energy; tests
// bound the energy against the best curl-free competitor (the gradient
// fitted to eq. 4.1's field). estimate_surface (autoshade.h) solves each
// region alone on its bounding box and reports the worst region's residual.

#include <functional>
#include <vector>

#include "core/autoshade/grid.h"
#include "core/status.h"

namespace celfx::autoshade {

struct InpaintProblem {
  GridShape shape;
  std::vector<int32_t> labels;  ///< regions, kNoRegion outside
  std::vector<float> weight;    ///< w = eta / 2 on Gamma, 0 elsewhere
  std::vector<float> n1, n2;    ///< n* where weight > 0
};

struct InpaintOptions {
  double tolerance = 1e-4;             ///< inner linear solves (relative residual)
  int max_iterations = 200;            ///< per inner solve
  double constraint_tolerance = 2e-3;  ///< eq. 4.2: outer stopping rule
  int max_outer = 24;                  ///< eq. 4.2: outer iterations (at most) on the finest level
  int max_outer_coarse = 20;           ///< eq. 4.2: outer iterations on each coarser level
  double penalty = 2.0;                ///< eq. 4.2: rho
  int n_sweeps = 1;                    ///< eq. 4.2: symmetric Gauss-Seidel sweeps of each n-step
  int projection_iterations = 1;       ///< eq. 4.2: MG-PCG iterations (at most) of each warm-started phi-step
  int coarsest_size = 12;              ///< eq. 4.2: pyramid stops when both sides are at most this
};

struct InpaintResult {
  std::vector<double> n1, n2;  ///< dense vectors
  std::vector<double> phi;     ///< eq. 4.2: the potential, n = grad phi; eq. 4.1: empty
  int iterations = 0;          ///< eq. 4.2: outer iterations on the finest level; eq. 4.1: CG iterations
  int linear_iterations = 0;   ///< CG iterations of all solves
  double residual = 0.0;       ///< eq. 4.2: final primal residual; eq. 4.1: worst relative residual
  double energy = 0.0;         ///< E(n) of the result
  bool converged = false;
};

/// E(n) of the problem (for tests and reports).
double inpaint_energy(const InpaintProblem& p, const std::vector<double>& n1, const std::vector<double>& n2);

Status inpaint_h1(InpaintResult& out, const InpaintProblem& p, const InpaintOptions& opt, int nthreads,
                  const std::function<bool()>& aborted = {});

Status inpaint_divergence_free(InpaintResult& out, const InpaintProblem& p, const InpaintOptions& opt, int nthreads,
                               const std::function<bool()>& aborted = {});

}  // namespace celfx::autoshade
