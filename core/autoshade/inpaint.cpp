// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/inpaint.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/algo/parallel.h"
#include "core/autoshade/multigrid.h"
#include "core/autoshade/surface.h"

namespace celfx::autoshade {
namespace {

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

// Values of a coarse array on the fine grid, times `scale` (a potential in
// pixel units doubles). Bilinear: a fine pixel's centre lies a quarter cell
// from its parent's centre, so it takes 9/16 of its parent, 3/16 of each of
// the two coarse cells beside it towards it and 1/16 of the diagonal one,
// counting only cells of the fine pixel's region (weights renormalised), so
// no value crosses a region edge. A pixel with none of those cells in its
// region takes the first of its parent's 8 neighbours that is, else 0.
// (Piecewise-constant prolongation turned a smooth coarse potential into
// steps whose gradient the finest level then spent its iterations undoing.)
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
      const int sx = (x & 1) ? 1 : -1, sy = (y & 1) ? 1 : -1;
      double acc = 0, wsum = 0;
      const int ox[4] = {0, sx, 0, sx}, oy[4] = {0, 0, sy, sy};
      const double wt[4] = {9, 3, 3, 1};
      for (int k = 0; k < 4; ++k) {
        const int nx = X + ox[k], ny = Y + oy[k];
        if (!cs.contains(nx, ny)) continue;
        const size_t ci = cs.index(nx, ny);
        if (c.labels[ci] != r) continue;
        acc += wt[k] * coarse[ci];
        wsum += wt[k];
      }
      if (wsum > 0) {
        fine[i] = scale * acc / wsum;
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

// Levels of at most this many pixels are "small" (see inpaint_divergence_free).
constexpr size_t kSmallLevelPixels = 64 * 64;

struct LevelState {
  std::vector<double> n1, n2, phi, u1, u2;
};

// Sums of K terms per fixed block of kReductionRows rows, blocks added in
// order: the same bits for any split of the rows over threads. `body(i0,
// i1, y0, y1, acc)` handles rows [y0, y1) (pixels [i0, i1)), adding into acc.
template <int K, typename Body>
std::array<double, K> block_sums(GridShape s, int nthreads, const Body& body) {
  const int nblocks = (s.height + kReductionRows - 1) / kReductionRows;
  std::vector<std::array<double, K>> partial{size_t(nblocks)};
  parallel_for(0, nblocks, threads_for(s.size(), nthreads), [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int y0 = b * kReductionRows, y1 = std::min(s.height, y0 + kReductionRows);
      std::array<double, K>& acc = partial[size_t(b)];
      acc.fill(0.0);
      body(s.index(0, y0), s.index(0, y1), y0, y1, acc);
    }
  });
  std::array<double, K> total{};
  for (const auto& p : partial)
    for (int k = 0; k < K; ++k) total[size_t(k)] += p[size_t(k)];
  return total;
}

// Runs the augmented Lagrangian iteration on one level from `st`; `refit`:
// first fit phi to the prolonged n + u (the prolonged phi only starts it).
Status alm_level(LevelState& st, const InpaintProblem& p, const InpaintOptions& opt, int max_outer, bool refit,
                 int nthreads, const std::function<bool()>& aborted, InpaintResult& out) {
  const GridShape s = p.shape;
  const Multigrid laplacian(region_laplacian(s, p.labels));
  LinkOperator op_n = region_laplacian(s, p.labels);
  const double rho = opt.penalty;
  for (size_t i = 0; i < s.size(); ++i)
    if (p.labels[i] != kNoRegion) op_n.shift[i] = float(p.weight[i] + rho);
  const Multigrid smoother(std::move(op_n), Multigrid::Options{1, 1 << 30, 0});
  const int nt = threads_for(s.size(), nthreads);

  // Every array of the iteration is allocated once per level.
  std::vector<double> g1, g2, b1(s.size()), b2(s.size()), rhs(s.size());
  // phi-step: project n + u onto gradients, warm-started from the last phi.
  auto phi_step = [&] {
    potential_rhs_sum(rhs, s, p.labels, st.n1, st.u1, st.n2, st.u2, nthreads);
    out.linear_iterations +=
        laplacian.solve(st.phi, rhs, opt.tolerance, opt.projection_iterations, nthreads, aborted).iterations;
  };
  if (refit) phi_step();
  potential_gradient(g1, g2, s, p.labels, st.phi, nthreads);
  out.iterations = 0;
  out.converged = false;
  // The n-step's right-hand side w n* + rho (grad phi - u); after the first
  // iteration it is formed in the pass that updates grad phi and u.
  parallel_for(0, s.height, nt, [&](int y0, int y1) {
    for (size_t i = s.index(0, y0), e = s.index(0, y1); i < e; ++i) {
      if (p.labels[i] == kNoRegion) {
        b1[i] = b2[i] = 0;
        continue;
      }
      b1[i] = double(p.weight[i]) * p.n1[i] + rho * (g1[i] - st.u1[i]);
      b2[i] = double(p.weight[i]) * p.n2[i] + rho * (g2[i] - st.u2[i]);
    }
  });
  for (int it = 1; it <= max_outer; ++it) {
    if (aborted && aborted()) return Status::aborted();
    // n-step: (L + w + rho) n = w n* + rho (grad phi - u).
    // The n-step's operator has a shift of at least rho against link
    // weights of 1 (condition number below (8 + w + rho) / rho): a few
    // Gauss-Seidel sweeps from the previous n solve it as far as the outer
    // iteration needs.
    smoother.relax(st.n1, b1, opt.n_sweeps, nthreads);
    smoother.relax(st.n2, b2, opt.n_sweeps, nthreads);
    phi_step();
    // In one pass: the new grad phi, the multiplier update u += n - grad phi,
    // the next n-step's right-hand side and the sums of the stopping rule
    // (|n - grad phi|^2, |grad phi|^2, |grad phi - previous grad phi|^2).
    const std::array<double, 3> sums = block_sums<3>(s, nthreads, [&](size_t, size_t, int y0, int y1, auto& acc) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < s.width; ++x) {
          const size_t i = s.index(x, y);
          if (p.labels[i] == kNoRegion) continue;
          double q1, q2;
          gradient_at(q1, q2, s, p.labels, st.phi, x, y, i);
          const double d1 = st.n1[i] - q1, d2 = st.n2[i] - q2;
          const double c1 = q1 - g1[i], c2 = q2 - g2[i];
          st.u1[i] += d1;
          st.u2[i] += d2;
          g1[i] = q1;
          g2[i] = q2;
          b1[i] = double(p.weight[i]) * p.n1[i] + rho * (q1 - st.u1[i]);
          b2[i] = double(p.weight[i]) * p.n2[i] + rho * (q2 - st.u2[i]);
          acc[0] += d1 * d1 + d2 * d2;
          acc[1] += q1 * q1 + q2 * q2;
          acc[2] += c1 * c1 + c2 * c2;
        }
    });
    const double scale = std::max(sums[1], 1e-30);
    out.iterations = it;
    out.residual = std::sqrt(sums[0] / scale);
    if (out.residual <= opt.constraint_tolerance && std::sqrt(sums[2] / scale) <= opt.constraint_tolerance) {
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
    // A small finest level (a region of a few thousand pixels: eyes,
    // mouths, specks) costs nothing next to a large one and gets the
    // coarsest level's cap, so it stops by the rule, not the cap.
    const bool coarsest = k + 1 == levels.size();
    const bool small_finest = k == 0 && lv.shape.size() <= kSmallLevelPixels;
    const int max_outer = coarsest || small_finest ? std::max(opt.max_outer, 10 * opt.max_outer_coarse)
                          : k == 0                 ? opt.max_outer
                                                   : opt.max_outer_coarse;
    const Status status = alm_level(st, lv, opt, max_outer, !coarsest, nthreads, aborted, level_out);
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
