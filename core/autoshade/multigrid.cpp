// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/multigrid.h"

#include <algorithm>
#include <cmath>

#include "core/algo/parallel.h"

namespace celfx::autoshade {
namespace {

// Rows [y0, y1) of the grid in chunks on up to `nthreads` threads.
void for_rows(const GridShape& s, int nthreads, const std::function<void(int, int)>& body) {
  parallel_for(0, s.height, threads_for(s.size(), nthreads), body);
}

// Sum over the grid of term(i), in double, per fixed block of rows.
double grid_sum(const GridShape& s, int nthreads, const std::function<double(size_t, size_t)>& span_sum) {
  const int nblocks = (s.height + kReductionRows - 1) / kReductionRows;
  std::vector<double> partial(size_t(nblocks), 0.0);
  parallel_for(0, nblocks, threads_for(s.size(), nthreads), [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int y0 = b * kReductionRows, y1 = std::min(s.height, y0 + kReductionRows);
      partial[size_t(b)] = span_sum(s.index(0, y0), s.index(0, y1));
    }
  });
  double total = 0;
  for (double p : partial) total += p;
  return total;
}

double dot(const GridShape& s, const std::vector<double>& a, const std::vector<double>& b, int nthreads) {
  return grid_sum(s, nthreads, [&](size_t i0, size_t i1) {
    double acc = 0;
    for (size_t i = i0; i < i1; ++i) acc += double(a[i]) * double(b[i]);
    return acc;
  });
}

// body(i0, i1) over each row's active span [i0, i1) in rows [y0, y1).
// Outside the spans the V-cycle's arrays and CG's z, p, q hold 0 (never
// written there), so loops that only read or write those skip them with the
// same bits: a sum only loses terms that are exactly 0.
template <typename Body>
void for_spans(const GridShape& s, const RowSpans& sp, int y0, int y1, const Body& body) {
  for (int y = y0; y < y1; ++y) {
    const int xb = sp.begin[size_t(y)], xe = sp.end[size_t(y)];
    if (xe > xb) body(s.index(xb, y), s.index(0, y) + size_t(xe));
  }
}

// out = f - A u over rows [y0, y1), or out = A u when `fv` is null; the
// interior of a row (both neighbours in the grid) without bounds tests.
// Only the row's active span [xb, xe) is computed (spans.h of Level);
// outside it A u = 0 (no link, no shift), so out = f there, or 0.
template <typename T, typename R>
void residual_rows(const LinkOperator& a, const RowSpans& spans, const std::vector<T>& uv,
                   const std::vector<T>* fv, std::vector<R>& outv, int y0, int y1) {
  const int h = a.shape.height;
  const T* u = uv.data();
  for (int y = y0; y < y1; ++y) {
    const size_t row = a.shape.index(0, y);
    const int xb = spans.begin[size_t(y)], xe = spans.end[size_t(y)];
    {
      R* o = outv.data() + row;
      const T* fr = fv ? fv->data() + row : nullptr;
      for (int x = 0; x < xb; ++x) o[x] = fr ? R(fr[x]) : R(0);
      for (int x = std::max(xb, xe); x < a.shape.width; ++x) o[x] = fr ? R(fr[x]) : R(0);
    }
    if (xe <= xb) continue;
    const int w = a.shape.width;
    const bool up = y + 1 < h, down = y > 0;
    const float* east = a.east.data() + row;
    const float* north = a.north.data() + row;
    const float* south = down ? a.north.data() + row - size_t(w) : nullptr;
    const float* shift = a.shift.data() + row;
    const T* ur = u + row;
    const T* un = up ? ur + w : nullptr;
    const T* us = down ? ur - w : nullptr;
    const T* f = fv ? fv->data() + row : nullptr;
    R* out = outv.data() + row;
    auto pixel = [&](int x) {
      const T ui = ur[x];
      T acc = shift[x] * ui;
      if (x + 1 < w) acc += east[x] * (ui - ur[x + 1]);
      if (x > 0) acc += east[x - 1] * (ui - ur[x - 1]);
      if (up) acc += north[x] * (ui - un[x]);
      if (down) acc += south[x] * (ui - us[x]);
      out[x] = f ? R(f[x] - acc) : R(acc);
    };
    if (!up || !down || w < 3) {
      for (int x = xb; x < xe; ++x) pixel(x);
      continue;
    }
    int x = xb;
    if (x == 0) pixel(x++);
    const int xi = std::min(xe, w - 1);
    for (; x < xi; ++x) {
      const T ui = ur[x];
      const T acc = shift[x] * ui + east[x] * (ui - ur[x + 1]) + east[x - 1] * (ui - ur[x - 1]) +
                    north[x] * (ui - un[x]) + south[x] * (ui - us[x]);
      out[x] = f ? R(f[x] - acc) : R(acc);
    }
    if (x < xe) pixel(x);
  }
}

// One red-black half sweep over rows [y0, y1): pixels with (x + y) % 2 ==
// colour, each set from its neighbours, which are all of the other colour.
// Only the row's active span is visited (an inactive pixel stays 0).
template <typename T>
void smooth_rows(const LinkOperator& a, const RowSpans& spans, const std::vector<float>& inv_diag,
                 std::vector<T>& uv, const std::vector<T>& fv, int colour, int y0, int y1) {
  const int w = a.shape.width, h = a.shape.height;
  T* u = uv.data();
  for (int y = y0; y < y1; ++y) {
    const int xb = spans.begin[size_t(y)], xe = spans.end[size_t(y)];
    if (xe <= xb) continue;
    const size_t row = a.shape.index(0, y);
    const bool up = y + 1 < h, down = y > 0;
    const float* east = a.east.data() + row;
    const float* north = a.north.data() + row;
    const float* south = down ? a.north.data() + row - size_t(w) : nullptr;
    const float* inv = inv_diag.data() + row;
    T* ur = u + row;
    const T* un = up ? ur + w : nullptr;
    const T* us = down ? ur - w : nullptr;
    const T* f = fv.data() + row;
    auto pixel = [&](int x) {
      if (inv[x] == 0.0f) return;
      T acc = f[x];
      if (x + 1 < w) acc += east[x] * ur[x + 1];
      if (x > 0) acc += east[x - 1] * ur[x - 1];
      if (up) acc += north[x] * un[x];
      if (down) acc += south[x] * us[x];
      ur[x] = acc * inv[x];
    };
    // The first pixel of the span with (x + y) % 2 == colour.
    const int first = xb + ((xb ^ (y + colour)) & 1);
    if (!up || !down || w < 3) {
      for (int x = first; x < xe; x += 2) pixel(x);
      continue;
    }
    int x = first;
    if (x == 0) {
      pixel(0);
      x = 2;
    }
    // Inactive pixels have inv = 0 and all their links 0: the product
    // leaves them at 0 with no test.
    const int xi = std::min(xe, w - 1);
    for (; x < xi; x += 2)
      ur[x] = (f[x] + east[x] * ur[x + 1] + east[x - 1] * ur[x - 1] + north[x] * un[x] + south[x] * us[x]) * inv[x];
    if (x < xe) pixel(x);
  }
}

}  // namespace

RowSpans row_spans(const LinkOperator& a) {
  const GridShape s = a.shape;
  RowSpans sp;
  sp.begin.assign(size_t(s.height), 0);
  sp.end.assign(size_t(s.height), 0);
  for (int y = 0; y < s.height; ++y) {
    int xb = s.width, xe = 0;
    for (int x = 0; x < s.width; ++x) {
      const size_t i = s.index(x, y);
      const bool active = a.shift[i] > 0 || a.east[i] > 0 || a.north[i] > 0 || (x > 0 && a.east[i - 1] > 0) ||
                          (y > 0 && a.north[i - size_t(s.width)] > 0);
      if (active) xb = std::min(xb, x), xe = x + 1;
    }
    if (xe > xb) sp.begin[size_t(y)] = xb, sp.end[size_t(y)] = xe;
  }
  return sp;
}

LinkOperator region_laplacian(GridShape shape, const std::vector<int32_t>& labels) {
  LinkOperator op(shape);
  for (int y = 0; y < shape.height; ++y)
    for (int x = 0; x < shape.width; ++x) {
      const size_t i = shape.index(x, y);
      const int32_t l = labels[i];
      if (l == kNoRegion) continue;
      if (x + 1 < shape.width && labels[i + 1] == l) op.east[i] = 1.0f;
      if (y + 1 < shape.height && labels[i + size_t(shape.width)] == l) op.north[i] = 1.0f;
    }
  return op;
}

void apply_operator(const LinkOperator& a, const std::vector<double>& u, std::vector<double>& out, int nthreads) {
  out.resize(a.shape.size());
  const RowSpans spans = row_spans(a);
  for_rows(a.shape, nthreads, [&](int y0, int y1) { residual_rows<double, double>(a, spans, u, nullptr, out, y0, y1); });
}

Multigrid::Multigrid(LinkOperator fine, Options options) : options_(options) {
  levels_.push_back(Level{std::move(fine), {}, {}, {}, {}, {}});
  // Coarsen until both sides are small; each coarse cell aggregates the 2x2
  // (or 2x1, 1x2 at an odd edge or a side of 1) fine cells under it.
  while (true) {
    const GridShape fs = levels_.back().op.shape;
    if (fs.width <= options_.coarsest_size && fs.height <= options_.coarsest_size) break;
    if (fs.width <= 1 && fs.height <= 1) break;
    const GridShape cs{fs.width > 1 ? (fs.width + 1) / 2 : 1, fs.height > 1 ? (fs.height + 1) / 2 : 1};
    const int fx = fs.width > 1 ? 2 : 1, fy = fs.height > 1 ? 2 : 1;
    LinkOperator c(cs);
    const LinkOperator& f = levels_.back().op;
    for (int Y = 0; Y < cs.height; ++Y)
      for (int X = 0; X < cs.width; ++X) {
        const size_t ci = cs.index(X, Y);
        float shift = 0, east = 0, north = 0;
        for (int dy = 0; dy < fy; ++dy)
          for (int dx = 0; dx < fx; ++dx) {
            const int x = X * fx + dx, y = Y * fy + dy;
            if (!fs.contains(x, y)) continue;
            const size_t i = fs.index(x, y);
            shift += f.shift[i];
            // Fine links leaving the aggregate to the east / north.
            if (dx == fx - 1 && X + 1 < cs.width) east += f.east[i];
            if (dy == fy - 1 && Y + 1 < cs.height) north += f.north[i];
          }
        c.shift[ci] = shift;
        c.east[ci] = 0.5f * east;
        c.north[ci] = 0.5f * north;
      }
    levels_.push_back(Level{std::move(c), {}, {}, {}, {}, {}});
  }
  for (Level& lv : levels_) {
    const GridShape s = lv.op.shape;
    lv.inv_diag.assign(s.size(), 0.0f);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t i = s.index(x, y);
        float d = lv.op.shift[i] + lv.op.east[i] + lv.op.north[i];
        if (x > 0) d += lv.op.east[i - 1];
        if (y > 0) d += lv.op.north[i - size_t(s.width)];
        lv.inv_diag[i] = d > 0 ? 1.0f / d : 0.0f;
      }
    lv.spans = row_spans(lv.op);
    lv.u.assign(s.size(), 0.0f);
    lv.f.assign(s.size(), 0.0f);
    lv.r.assign(s.size(), 0.0f);
  }
}

void Multigrid::smooth(const Level& lv, std::vector<float>& u, const std::vector<float>& f, int colour,
                       int nthreads) const {
  for_rows(lv.op.shape, nthreads, [&](int y0, int y1) { smooth_rows(lv.op, lv.spans, lv.inv_diag, u, f, colour, y0, y1); });
}

// V-cycle on level `l` for levels_[l].f, from the guess in levels_[l].u.
void Multigrid::cycle(size_t l, int nthreads) const {
  const Level& lv = levels_[l];
  if (l + 1 == levels_.size()) {
    for (int s = 0; s < options_.coarsest_sweeps; ++s) {
      smooth(lv, lv.u, lv.f, 0, 1);
      // Red, black, red: the symmetric sweep red-black-black-red with its
      // second black half dropped, which would only repeat the first (a
      // black pixel depends on red ones only) - the same bits.
      smooth(lv, lv.u, lv.f, 1, 1);
      smooth(lv, lv.u, lv.f, 0, 1);
    }
    return;
  }
  for (int s = 0; s < options_.smoothing_sweeps; ++s) {
    smooth(lv, lv.u, lv.f, 0, nthreads);
    smooth(lv, lv.u, lv.f, 1, nthreads);
  }
  const GridShape fs = lv.op.shape;
  for_rows(fs, nthreads, [&](int y0, int y1) { residual_rows(lv.op, lv.spans, lv.u, &lv.f, lv.r, y0, y1); });
  // Restriction R = P^T: a coarse residual is the sum of its children's.
  const Level& cv = levels_[l + 1];
  const GridShape cs = cv.op.shape;
  const int fx = fs.width > 1 ? 2 : 1, fy = fs.height > 1 ? 2 : 1;
  for_rows(cs, nthreads, [&](int Y0, int Y1) {
    for (int Y = Y0; Y < Y1; ++Y)
      for (int X = 0; X < cs.width; ++X) {
        float sum = 0;
        for (int dy = 0; dy < fy; ++dy)
          for (int dx = 0; dx < fx; ++dx) {
            const int x = X * fx + dx, y = Y * fy + dy;
            if (fs.contains(x, y)) sum += lv.r[fs.index(x, y)];
          }
        const size_t ci = cs.index(X, Y);
        cv.f[ci] = cv.inv_diag[ci] == 0.0f ? 0.0f : sum;
        cv.u[ci] = 0.0f;
      }
  });
  cycle(l + 1, nthreads);
  // Piecewise-constant prolongation of the correction.
  for_rows(fs, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = lv.spans.begin[size_t(y)]; x < lv.spans.end[size_t(y)]; ++x) {
        const size_t i = fs.index(x, y);
        if (lv.inv_diag[i] != 0.0f) lv.u[i] += cv.u[cs.index(x / fx, y / fy)];
      }
  });
  for (int s = 0; s < options_.smoothing_sweeps; ++s) {
    smooth(lv, lv.u, lv.f, 1, nthreads);
    smooth(lv, lv.u, lv.f, 0, nthreads);
  }
}

void Multigrid::relax(std::vector<double>& u, const std::vector<double>& f, int sweeps, int nthreads) const {
  const Level& top = levels_.front();
  if (u.size() != top.op.shape.size()) u.assign(top.op.shape.size(), 0.0);
  auto half = [&](int colour) {
    for_rows(top.op.shape, nthreads, [&](int y0, int y1) { smooth_rows(top.op, top.spans, top.inv_diag, u, f, colour, y0, y1); });
  };
  for (int k = 0; k < sweeps; ++k) {
    half(0);
    half(1);  // red-black-black-red less its repeated black half (the same bits)
    half(0);
  }
}

void Multigrid::vcycle(std::vector<double>& z, const std::vector<double>& r, int nthreads) const {
  const Level& top = levels_.front();
  const GridShape s = top.op.shape;
  for_rows(s, nthreads, [&](int y0, int y1) {
    for (size_t i = s.index(0, y0), e = s.index(0, y1); i < e; ++i) {
      top.f[i] = top.inv_diag[i] == 0.0f ? 0.0f : float(r[i]);
      top.u[i] = 0.0f;
    }
  });
  cycle(0, nthreads);
  z.resize(s.size());
  for_rows(s, nthreads, [&](int y0, int y1) {
    for (size_t i = s.index(0, y0), e = s.index(0, y1); i < e; ++i) z[i] = double(top.u[i]);
  });
}

double Multigrid::precondition(std::vector<double>& z, const std::vector<double>& r, int nthreads) const {
  const Level& top = levels_.front();
  const GridShape s = top.op.shape;
  for_rows(s, nthreads, [&](int y0, int y1) {
    for_spans(s, top.spans, y0, y1, [&](size_t i0, size_t i1) {
      for (size_t i = i0; i < i1; ++i) {
        top.f[i] = top.inv_diag[i] == 0.0f ? 0.0f : float(r[i]);
        top.u[i] = 0.0f;
      }
    });
  });
  cycle(0, nthreads);
  z.resize(s.size());
  return grid_sum(s, nthreads, [&](size_t i0, size_t i1) {
    double acc = 0;
    for_spans(s, top.spans, int(i0 / size_t(s.width)), int(i1 / size_t(s.width)), [&](size_t j0, size_t j1) {
      for (size_t i = j0; i < j1; ++i) {
        z[i] = double(top.u[i]);
        acc += r[i] * z[i];
      }
    });
    return acc;
  });
}

SolveReport Multigrid::solve(std::vector<double>& u, const std::vector<double>& f, double tolerance,
                             int max_iterations, int nthreads, const std::function<bool()>& aborted) const {
  SolveReport rep;
  if (levels_.empty()) return rep;
  const LinkOperator& a = fine();
  const Level& top = levels_.front();
  const GridShape s = a.shape;
  if (u.size() != s.size()) u.assign(s.size(), 0.0);
  std::vector<double>& r = r_;
  std::vector<double>& z = z_;
  std::vector<double>& p = p_;
  std::vector<double>& q = q_;
  r.resize(s.size());
  q.resize(s.size());
  // r = f - A u, |f|^2 and |r|^2 in one pass (per reduction block:
  // deterministic; the same sums as separate passes).
  const int nblocks = (s.height + kReductionRows - 1) / kReductionRows;
  std::vector<double> ff(size_t(nblocks), 0.0), rr(size_t(nblocks), 0.0);
  parallel_for(0, nblocks, threads_for(s.size(), nthreads), [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int y0 = b * kReductionRows, y1 = std::min(s.height, y0 + kReductionRows);
      residual_rows(a, top.spans, u, &f, r, y0, y1);
      double af = 0, ar = 0;
      for (size_t i = s.index(0, y0), e = s.index(0, y1); i < e; ++i) af += f[i] * f[i], ar += r[i] * r[i];
      ff[size_t(b)] = af;
      rr[size_t(b)] = ar;
    }
  });
  double fsum = 0, rsum = 0;
  for (int b = 0; b < nblocks; ++b) fsum += ff[size_t(b)], rsum += rr[size_t(b)];
  const double fnorm = std::sqrt(fsum);
  if (fnorm == 0.0) {
    std::fill(u.begin(), u.end(), 0.0);
    rep.converged = true;
    return rep;
  }
  double rnorm = std::sqrt(rsum);
  rep.relative_residual = rnorm / fnorm;
  if (rep.relative_residual <= tolerance) {
    rep.converged = true;
    return rep;
  }
  double rz = precondition(z, r, nthreads);
  // p = z: take z's buffer (z is wholly rewritten by its next precondition).
  p.swap(z);
  for (int it = 1; it <= max_iterations; ++it) {
    if (aborted && aborted()) return rep;
    // q = A p and p.q in one pass (per reduction block, so deterministic).
    const double pq = grid_sum(s, nthreads, [&](size_t i0, size_t i1) {
      const int y0 = int(i0 / size_t(s.width)), y1 = int(i1 / size_t(s.width));
      residual_rows<double, double>(a, top.spans, p, nullptr, q, y0, y1);
      double acc = 0;
      for_spans(s, top.spans, y0, y1, [&](size_t j0, size_t j1) {
        for (size_t i = j0; i < j1; ++i) acc += p[i] * q[i];
      });
      return acc;
    });
    if (!(pq > 0)) break;  // p in the null space: nothing left to reduce
    const double alpha = rz / pq;
    rnorm = std::sqrt(grid_sum(s, nthreads, [&](size_t i0, size_t i1) {
      double acc = 0;
      for (size_t i = i0; i < i1; ++i) {
        u[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        acc += r[i] * r[i];
      }
      return acc;
    }));
    rep.iterations = it;
    rep.relative_residual = rnorm / fnorm;
    if (rep.relative_residual <= tolerance) {
      rep.converged = true;
      break;
    }
    if (it == max_iterations) break;  // no use preconditioning a direction never taken
    const double rz_next = precondition(z, r, nthreads);
    const double beta = rz_next / rz;
    rz = rz_next;
    for_rows(s, nthreads, [&](int y0, int y1) {
      for_spans(s, top.spans, y0, y1, [&](size_t j0, size_t j1) {
        for (size_t i = j0; i < j1; ++i) p[i] = z[i] + beta * p[i];
      });
    });
  }
  // The recursive residual drifts from the true one: a solve that claims
  // convergence reports the true one. One stopped by its iteration limit
  // (an inexact inner solve, as eq. 4.2's projections are) reports the
  // recursive one and no convergence, sparing a pass over the grid.
  if (!rep.converged && rep.iterations == max_iterations) return rep;
  for_rows(s, nthreads, [&](int y0, int y1) { residual_rows(a, top.spans, u, &f, r, y0, y1); });
  rep.relative_residual = std::sqrt(dot(s, r, r, nthreads)) / fnorm;
  rep.converged = rep.relative_residual <= tolerance * 1.5;
  return rep;
}

SolveReport Multigrid::solve_vcycles(std::vector<double>& u, const std::vector<double>& f, double tolerance,
                                     int max_iterations, int nthreads) const {
  SolveReport rep;
  const GridShape s = fine().shape;
  if (u.size() != s.size()) u.assign(s.size(), 0.0);
  const double fnorm = std::sqrt(dot(s, f, f, nthreads));
  if (fnorm == 0.0) {
    std::fill(u.begin(), u.end(), 0.0);
    rep.converged = true;
    return rep;
  }
  // Correction form: u += V(f - A u), the residual in double.
  std::vector<double> r(s.size()), z;
  for (int it = 0; it <= max_iterations; ++it) {
    for_rows(s, nthreads, [&](int y0, int y1) { residual_rows(fine(), levels_.front().spans, u, &f, r, y0, y1); });
    rep.relative_residual = std::sqrt(dot(s, r, r, nthreads)) / fnorm;
    rep.iterations = it;
    if (rep.relative_residual <= tolerance) {
      rep.converged = true;
      break;
    }
    if (it == max_iterations) break;
    vcycle(z, r, nthreads);
    for (size_t i = 0; i < s.size(); ++i) u[i] += z[i];
  }
  return rep;
}

}  // namespace celfx::autoshade
