// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/inpaint.h"

#include <algorithm>
#include <cmath>

#include "core/algo/parallel.h"
#include "core/autoshade/multigrid.h"
#include "core/autoshade/surface.h"

namespace celfx::autoshade {
namespace {

// Sum of squares of (a - b) over the region pixels, and of b.
struct Norms {
  double diff = 0, ref = 0;
};
Norms norms(const std::vector<int32_t>& labels, const std::vector<double>& a1, const std::vector<double>& a2,
            const std::vector<double>& b1, const std::vector<double>& b2) {
  Norms n;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == kNoRegion) continue;
    const double d1 = a1[i] - b1[i], d2 = a2[i] - b2[i];
    n.diff += d1 * d1 + d2 * d2;
    n.ref += b1[i] * b1[i] + b2[i] * b2[i];
  }
  return n;
}

// The problem on a grid of 2x2 cells: the majority region of the children
// (ties to the smaller label), fidelity weights of that region's children
// summed (a stroke crosses about two children of a cell: its weight per
// unit length is kept), n* their weighted mean.
InpaintProblem restrict_problem(const InpaintProblem& f) {
  const GridShape fs = f.shape;
  InpaintProblem c;
  c.shape = GridShape{(fs.width + 1) / 2, (fs.height + 1) / 2};
  const GridShape cs = c.shape;
  c.labels.assign(cs.size(), kNoRegion);
  c.weight.assign(cs.size(), 0.0f);
  c.n1.assign(cs.size(), 0.0f);
  c.n2.assign(cs.size(), 0.0f);
  for (int Y = 0; Y < cs.height; ++Y)
    for (int X = 0; X < cs.width; ++X) {
      int32_t lab[4];
      int n = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx)
          if (fs.contains(2 * X + dx, 2 * Y + dy)) {
            const int32_t l = f.labels[fs.index(2 * X + dx, 2 * Y + dy)];
            if (l != kNoRegion) lab[n++] = l;
          }
      if (n == 0) continue;
      int32_t best = kNoRegion;
      int best_count = 0;
      for (int a = 0; a < n; ++a) {
        int count = 0;
        for (int b = 0; b < n; ++b) count += lab[b] == lab[a];
        if (count > best_count || (count == best_count && lab[a] < best)) {
          best = lab[a];
          best_count = count;
        }
      }
      const size_t ci = cs.index(X, Y);
      c.labels[ci] = best;
      double w = 0, s1 = 0, s2 = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          if (!fs.contains(2 * X + dx, 2 * Y + dy)) continue;
          const size_t i = fs.index(2 * X + dx, 2 * Y + dy);
          if (f.labels[i] != best || f.weight[i] <= 0) continue;
          w += f.weight[i];
          s1 += double(f.weight[i]) * f.n1[i];
          s2 += double(f.weight[i]) * f.n2[i];
        }
      if (w > 0) {
        c.weight[ci] = float(w);
        c.n1[ci] = float(s1 / w);
        c.n2[ci] = float(s2 / w);
      }
    }
  return c;
}

// Values of a coarse array on the fine grid: from the parent cell when it
// holds the fine pixel's region, else from the first of its 8 neighbours
// that does, else 0; times `scale` (a potential in pixel units doubles).
void prolong(std::vector<double>& fine, const InpaintProblem& f, const std::vector<double>& coarse,
             const InpaintProblem& c, double scale) {
  const GridShape fs = f.shape, cs = c.shape;
  fine.assign(fs.size(), 0.0);
  for (int y = 0; y < fs.height; ++y)
    for (int x = 0; x < fs.width; ++x) {
      const size_t i = fs.index(x, y);
      const int32_t r = f.labels[i];
      if (r == kNoRegion) continue;
      const int X = x / 2, Y = y / 2;
      if (c.labels[cs.index(X, Y)] == r) {
        fine[i] = scale * coarse[cs.index(X, Y)];
        continue;
      }
      for (int k = 0; k < 8; ++k) {
        const int dx[8] = {1, -1, 0, 0, 1, -1, 1, -1}, dy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
        const int nx = X + dx[k], ny = Y + dy[k];
        if (cs.contains(nx, ny) && c.labels[cs.index(nx, ny)] == r) {
          fine[i] = scale * coarse[cs.index(nx, ny)];
          break;
        }
      }
    }
}

struct LevelState {
  std::vector<double> n1, n2, phi, u1, u2;
};

// Runs the augmented Lagrangian iteration on one level from `st`.
Status alm_level(LevelState& st, const InpaintProblem& p, const InpaintOptions& opt, int max_outer, int nthreads,
                 const std::function<bool()>& aborted, InpaintResult& out) {
  const GridShape s = p.shape;
  const Multigrid laplacian(region_laplacian(s, p.labels));
  LinkOperator op_n = region_laplacian(s, p.labels);
  const double rho = opt.penalty;
  for (size_t i = 0; i < s.size(); ++i)
    if (p.labels[i] != kNoRegion) op_n.shift[i] = float(p.weight[i] + rho);
  const Multigrid smoother(std::move(op_n), Multigrid::Options{1, 1 << 30, 0});

  std::vector<double> g1, g2, prev1, prev2, m1(s.size()), m2(s.size()), b1(s.size()), b2(s.size());
  potential_gradient(g1, g2, s, p.labels, st.phi, nthreads);
  out.iterations = 0;
  out.converged = false;
  for (int it = 1; it <= max_outer; ++it) {
    if (aborted && aborted()) return Status::aborted();
    // n-step: (L + w + rho) n = w n* + rho (grad phi - u).
    parallel_for(0, s.height, threads_for(s.size(), nthreads), [&](int y0, int y1) {
      for (size_t i = s.index(0, y0), e = s.index(0, y1); i < e; ++i) {
        if (p.labels[i] == kNoRegion) {
          b1[i] = b2[i] = 0;
          continue;
        }
        b1[i] = double(p.weight[i]) * p.n1[i] + rho * (g1[i] - st.u1[i]);
        b2[i] = double(p.weight[i]) * p.n2[i] + rho * (g2[i] - st.u2[i]);
      }
    });
    // The n-step's operator has a shift of at least rho against link
    // weights of 1 (condition number below (8 + w + rho) / rho): a few
    // Gauss-Seidel sweeps from the previous n solve it as far as the outer
    // iteration needs.
    smoother.relax(st.n1, b1, opt.n_sweeps, nthreads);
    smoother.relax(st.n2, b2, opt.n_sweeps, nthreads);
    // phi-step: project n + u onto gradients.
    for (size_t i = 0; i < s.size(); ++i) {
      m1[i] = st.n1[i] + st.u1[i];
      m2[i] = st.n2[i] + st.u2[i];
    }
    const SolveReport rp = fit_potential(st.phi, laplacian, p.labels, m1, m2, opt.tolerance,
                                         opt.projection_iterations, nthreads, aborted);
    out.linear_iterations += rp.iterations;
    prev1.swap(g1);
    prev2.swap(g2);
    potential_gradient(g1, g2, s, p.labels, st.phi, nthreads);
    // Multiplier update and stopping rule.
    for (size_t i = 0; i < s.size(); ++i) {
      if (p.labels[i] == kNoRegion) continue;
      st.u1[i] += st.n1[i] - g1[i];
      st.u2[i] += st.n2[i] - g2[i];
    }
    const Norms primal = norms(p.labels, st.n1, st.n2, g1, g2);
    const Norms change = norms(p.labels, g1, g2, prev1, prev2);
    const double scale = std::max(primal.ref, 1e-30);
    out.iterations = it;
    out.residual = std::sqrt(primal.diff / scale);
    if (out.residual <= opt.constraint_tolerance && std::sqrt(change.diff / scale) <= opt.constraint_tolerance) {
      out.converged = true;
      break;
    }
  }
  return Status::ok();
}

}  // namespace

double inpaint_energy(const InpaintProblem& p, const std::vector<double>& n1, const std::vector<double>& n2) {
  const GridShape s = p.shape;
  double e = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = s.index(x, y);
      const int32_t r = p.labels[i];
      if (r == kNoRegion) continue;
      if (x + 1 < s.width && p.labels[i + 1] == r)
        e += (n1[i] - n1[i + 1]) * (n1[i] - n1[i + 1]) + (n2[i] - n2[i + 1]) * (n2[i] - n2[i + 1]);
      const size_t j = i + size_t(s.width);
      if (y + 1 < s.height && p.labels[j] == r)
        e += (n1[i] - n1[j]) * (n1[i] - n1[j]) + (n2[i] - n2[j]) * (n2[i] - n2[j]);
      const double d1 = n1[i] - p.n1[i], d2 = n2[i] - p.n2[i];
      e += double(p.weight[i]) * (d1 * d1 + d2 * d2);
    }
  return e;
}

Status inpaint_h1(InpaintResult& out, const InpaintProblem& p, const InpaintOptions& opt, int nthreads,
                  const std::function<bool()>& aborted) {
  out = InpaintResult{};
  const GridShape s = p.shape;
  LinkOperator op = region_laplacian(s, p.labels);
  for (size_t i = 0; i < s.size(); ++i)
    if (p.labels[i] != kNoRegion) op.shift[i] = p.weight[i];
  const Multigrid mg(std::move(op));
  std::vector<double> b(s.size());
  out.converged = true;
  for (int c = 0; c < 2; ++c) {
    const std::vector<float>& target = c == 0 ? p.n1 : p.n2;
    for (size_t i = 0; i < s.size(); ++i) b[i] = p.labels[i] == kNoRegion ? 0.0 : double(p.weight[i]) * target[i];
    std::vector<double>& n = c == 0 ? out.n1 : out.n2;
    const SolveReport r = mg.solve(n, b, opt.tolerance, opt.max_iterations, nthreads, aborted);
    if (aborted && aborted()) return Status::aborted();
    out.iterations += r.iterations;
    out.linear_iterations += r.iterations;
    out.residual = std::max(out.residual, r.relative_residual);
    out.converged = out.converged && r.converged;
  }
  out.energy = inpaint_energy(p, out.n1, out.n2);
  return Status::ok();
}

Status inpaint_divergence_free(InpaintResult& out, const InpaintProblem& p, const InpaintOptions& opt_in,
                               int nthreads, const std::function<bool()>& aborted) {
  out = InpaintResult{};
  const InpaintOptions& opt = opt_in;
  // The pyramid, finest first.
  std::vector<InpaintProblem> levels;
  levels.push_back(p);
  while (levels.back().shape.width > opt.coarsest_size || levels.back().shape.height > opt.coarsest_size)
    levels.push_back(restrict_problem(levels.back()));

  LevelState st;
  for (size_t k = levels.size(); k-- > 0;) {
    const InpaintProblem& lv = levels[k];
    const size_t n = lv.shape.size();
    if (k + 1 == levels.size()) {
      st.n1.assign(n, 0.0);
      st.n2.assign(n, 0.0);
      st.phi.assign(n, 0.0);
      st.u1.assign(n, 0.0);
      st.u2.assign(n, 0.0);
    } else {
      const InpaintProblem& c = levels[k + 1];
      LevelState fine;
      prolong(fine.n1, lv, st.n1, c, 1.0);
      prolong(fine.n2, lv, st.n2, c, 1.0);
      prolong(fine.u1, lv, st.u1, c, 1.0);
      prolong(fine.u2, lv, st.u2, c, 1.0);
      prolong(fine.phi, lv, st.phi, c, 2.0);
      st = std::move(fine);
    }
    InpaintResult level_out;
    // Coarse levels only start the next one: a few iterations carry their
    // smooth part; the finest level iterates to the stopping rule.
    // The coarsest level, a few cells across, converges fully for little.
    const bool coarsest = k + 1 == levels.size();
    const int max_outer = k == 0 ? opt.max_outer : coarsest ? 10 * opt.max_outer_coarse : opt.max_outer_coarse;
    const Status status = alm_level(st, lv, opt, max_outer, nthreads, aborted, level_out);
    if (!status) return status;
    out.linear_iterations += level_out.linear_iterations;
    if (k == 0) {
      out.iterations = level_out.iterations;
      out.residual = level_out.residual;
      out.converged = level_out.converged;
    }
  }
  potential_gradient(out.n1, out.n2, p.shape, p.labels, st.phi, nthreads);
  out.phi = std::move(st.phi);
  out.energy = inpaint_energy(p, out.n1, out.n2);
  return Status::ok();
}

}  // namespace celfx::autoshade
