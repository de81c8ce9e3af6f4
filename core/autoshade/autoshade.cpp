// SPDX-License-Identifier: Apache-2.0
// estimate_surface: the steps of autoshade.h in order, and the checks of
// its inputs.
#include "core/autoshade/autoshade.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "core/algo/parallel.h"
#include "core/autoshade/colour_wheel.h"
#include "core/autoshade/hair_strokes.h"
#include "core/autoshade/initial_vectors.h"
#include "core/autoshade/inpaint.h"
#include "core/autoshade/regions.h"
#include "core/autoshade/strokes.h"
#include "core/autoshade/surface.h"

namespace celfx::autoshade {
namespace {

// The first non-finite value in row order (rows scanned in parallel, the
// lowest row with one reported, so the message never depends on threads).
Status check_finite(ConstImageView v, const char* name, int nthreads) {
  const Roi b = v.bounds();
  std::vector<int> bad(size_t(std::max(b.height(), 0)), -1);
  parallel_for(b.y1, b.y2, threads_for(size_t(b.npixels()), nthreads), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* p = v.pixel(b.x1, y);
      for (int k = 0, n = b.width() * v.nchannels(); k < n; ++k)
        if (!std::isfinite(p[k])) {
          bad[size_t(y - b.y1)] = k;
          break;
        }
    }
  });
  for (int y = b.y1; y < b.y2; ++y)
    if (const int k = bad[size_t(y - b.y1)]; k >= 0)
      return Status::bad_input(std::string(name) + ": non-finite value at pixel (" +
                               std::to_string(b.x1 + k / v.nchannels()) + ", " + std::to_string(y) + ")");
  return Status::ok();
}

Status check_input(ConstImageView v, const Roi& frame, const char* name, int min_channels, int nthreads) {
  if (!v.valid()) return Status::bad_input(std::string(name) + ": missing image");
  if (v.bounds() != frame)
    return Status::bad_input(std::string(name) + ": bounds differ from the flats' (every input must have the same size)");
  if (v.nchannels() < min_channels)
    return Status::bad_input(std::string(name) + ": needs at least " + std::to_string(min_channels) + " channels");
  return check_finite(v, name, nthreads);
}

// One region's problem on its bounding box: its pixels keep their label,
// every other pixel is outside (kNoRegion) with no initial vector.
struct RegionBox {
  int32_t label = kNoRegion;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
  int64_t pixels = 0;
};

std::vector<RegionBox> region_boxes(GridShape s, const std::vector<int32_t>& labels, int count) {
  std::vector<RegionBox> boxes(size_t(std::max(count, 0)));
  for (int r = 0; r < count; ++r) {
    boxes[size_t(r)].label = r;
    boxes[size_t(r)].x0 = s.width;
    boxes[size_t(r)].y0 = s.height;
  }
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const int32_t l = labels[s.index(x, y)];
      if (l == kNoRegion) continue;
      RegionBox& b = boxes[size_t(l)];
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      ++b.pixels;
    }
  return boxes;
}

InpaintProblem region_problem(const InpaintProblem& p, const RegionBox& b) {
  InpaintProblem out;
  out.shape = GridShape{b.x1 - b.x0 + 1, b.y1 - b.y0 + 1};
  const size_t n = out.shape.size();
  out.labels.assign(n, kNoRegion);
  out.weight.assign(n, 0.0f);
  out.n1.assign(n, 0.0f);
  out.n2.assign(n, 0.0f);
  for (int y = 0; y < out.shape.height; ++y)
    for (int x = 0; x < out.shape.width; ++x) {
      const size_t i = p.shape.index(b.x0 + x, b.y0 + y), j = out.shape.index(x, y);
      if (p.labels[i] != b.label) continue;
      out.labels[j] = b.label;
      out.weight[j] = p.weight[i];
      out.n1[j] = p.n1[i];
      out.n2[j] = p.n2[i];
    }
  return out;
}

// Step 3 (and, for eq. 4.1, the potential of step 4), region by region.
// Regions never interact (inpaint.h), so each is solved alone on its
// bounding box: no sweep visits another region's pixels or the background,
// and the regions are spread over the threads. Every region's result is
// that of its own solve, whose bits do not depend on its thread count
// (multigrid.h), so the frame's bits do not depend on the schedule. A
// solve's cost is about its bounding box's area; a region costing more than
// 1/nthreads of the total is solved first, on every thread (one after
// another); the rest, costliest first, one region per thread at a time.
struct FieldResult {
  std::vector<double> n1, n2, phi;  // whole grid
  AutoShadeStats stats;             // iterations .. energy
};

Status solve_regions(FieldResult& out, const InpaintProblem& p, int count, const AutoShadeGeometryParams& params,
                     const InpaintOptions& opt, int nthreads, const std::function<bool()>& aborted) {
  const GridShape s = p.shape;
  out.n1.assign(s.size(), 0.0);
  out.n2.assign(s.size(), 0.0);
  out.phi.assign(s.size(), 0.0);
  std::vector<RegionBox> boxes = region_boxes(s, p.labels, count);
  // A solve's cost is about its bounding box's area (every sweep visits it).
  auto cost = [&](size_t r) { return int64_t(boxes[r].x1 - boxes[r].x0 + 1) * int64_t(boxes[r].y1 - boxes[r].y0 + 1); };
  std::vector<size_t> order;
  int64_t total = 0;
  for (size_t r = 0; r < boxes.size(); ++r)
    if (boxes[r].pixels > 0) order.push_back(r), total += cost(r);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cost(a) > cost(b); });
  struct RegionOut {
    InpaintResult field;
    SolveReport surface;
    Status status = Status::ok();
  };
  std::vector<RegionOut> results(boxes.size());
  auto solve_one = [&](size_t r, int threads) {
    RegionOut& ro = results[r];
    const RegionBox& b = boxes[r];
    const InpaintProblem rp = region_problem(p, b);
    ro.status = params.model == InpaintModel::H1 ? inpaint_h1(ro.field, rp, opt, threads, aborted)
                                                 : inpaint_divergence_free(ro.field, rp, opt, threads, aborted);
    if (!ro.status) return;
    if (ro.field.phi.empty()) {
      const Multigrid laplacian(region_laplacian(rp.shape, rp.labels));
      ro.surface = fit_potential(ro.field.phi, laplacian, rp.labels, ro.field.n1, ro.field.n2, params.tolerance,
                                 params.max_iterations, threads, aborted);
      if (aborted && aborted()) {
        ro.status = Status::aborted();
        return;
      }
    }
    // Back on the whole grid: only this region's pixels (disjoint from
    // every other region's, so regions may be written concurrently).
    for (int y = 0; y < rp.shape.height; ++y)
      for (int x = 0; x < rp.shape.width; ++x) {
        const size_t j = rp.shape.index(x, y);
        if (rp.labels[j] == kNoRegion) continue;
        const size_t i = s.index(b.x0 + x, b.y0 + y);
        out.n1[i] = ro.field.n1[j];
        out.n2[i] = ro.field.n2[j];
        out.phi[i] = ro.field.phi[j];
      }
    ro.field.n1 = {};
    ro.field.n2 = {};
    ro.field.phi = {};
  };
  const int nt = std::max(1, resolve_threads(nthreads));
  size_t first_small = 0;
  while (first_small < order.size() && nt > 1 && cost(order[first_small]) * nt > total)
    solve_one(order[first_small++], nt);
  std::atomic<size_t> next{first_small};
  parallel_for(0, nt, nt, [&](int, int) {
    for (size_t k; (k = next.fetch_add(1)) < order.size();) {
      if (aborted && aborted()) return;
      solve_one(order[k], 1);
    }
  });
  if (aborted && aborted()) return Status::aborted();
  AutoShadeStats& st = out.stats;
  st.converged = true;
  for (size_t r : order) {
    const RegionOut& ro = results[r];
    if (!ro.status) return ro.status;
    st.iterations = std::max(st.iterations, ro.field.iterations);
    st.linear_iterations += ro.field.linear_iterations + ro.surface.iterations;
    st.residual = std::max(st.residual, ro.field.residual);
    st.surface_residual = std::max(st.surface_residual, ro.surface.relative_residual);
    st.energy += ro.field.energy;
    st.converged = st.converged && ro.field.converged;
  }
  return Status::ok();
}

// img = an nch-channel image on frame, fill(i, pixel) per grid index; rows
// in parallel (each pixel is written from its own index only).
template <typename Fill>
void write_channels(Image& img, const Roi& frame, int nch, int nthreads, const Fill& fill) {
  img = Image(frame, nch);
  const GridShape s{frame.width(), frame.height()};
  parallel_for(0, s.height, threads_for(s.size(), nthreads), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* px = img.pixel(frame.x1, frame.y1 + y);
      for (size_t i = s.index(0, y), e = s.index(0, y + 1); i < e; ++i, px += nch) fill(i, px);
    }
  });
}

}  // namespace

Status validate(const AutoShadeGeometryParams& p) {
  auto bad = [](const char* name, const char* why) { return Status::bad_param(std::string(name) + ": " + why); };
  if (!(p.flat_tolerance >= 0 && p.flat_tolerance <= 1)) return bad("flat_tolerance", "must be in [0, 1]");
  if (p.min_region_pixels < 1) return bad("min_region_pixels", "must be at least 1");
  if (!(p.flats_alpha_threshold >= 0 && p.flats_alpha_threshold <= 1)) return bad("flats_alpha_threshold", "must be in [0, 1]");
  if (!(p.line_threshold > 0 && p.line_threshold <= 1)) return bad("line_threshold", "must be in (0, 1]");
  if (p.tangent_window < 1 || p.tangent_window > 32) return bad("tangent_window", "must be in [1, 32]");
  if (!std::isfinite(p.magnitude) || !std::isfinite(p.interior_magnitude) || !std::isfinite(p.guide_magnitude) ||
      !std::isfinite(p.hair_magnitude))
    return bad("magnitude", "magnitudes must be finite");
  if (!std::isfinite(p.rotation_deg)) return bad("rotation_deg", "must be finite");
  if (!(p.tjunction_damping >= 0 && p.tjunction_damping <= 1)) return bad("tjunction_damping", "must be in [0, 1]");
  if (!(p.tjunction_radius >= 0 && p.tjunction_radius < 1e4f)) return bad("tjunction_radius", "must be in [0, 1e4)");
  if (!(p.fidelity > 0 && p.fidelity < 1e6f)) return bad("fidelity", "must be in (0, 1e6)");
  if (!(p.tolerance > 0 && p.tolerance < 1)) return bad("tolerance", "must be in (0, 1)");
  if (!(p.constraint_tolerance > 0 && p.constraint_tolerance < 1)) return bad("constraint_tolerance", "must be in (0, 1)");
  if (p.max_iterations < 1) return bad("max_iterations", "must be at least 1");
  if (p.max_outer_iterations < 1) return bad("max_outer_iterations", "must be at least 1");
  if (!std::isfinite(p.height_scale) || !(p.height_scale >= 0)) return bad("height_scale", "must be finite and >= 0");
  return Status::ok();
}

namespace {
// The pixels of line art: those whose strength reaches the threshold, and
// the stronger of two neighbours (along x or y), both under it, that hold a
// line's whole crossing: together they reach the threshold and hold more
// than either pair they overlap along that axis. A line narrower than a
// pixel (any line of a proxy at 0.25) spreads its ink over two pixels
// according to where it falls on the grid: 0.75 in one, or 0.375 in each
// when it lies a pixel and a half further; by the first rule alone it is
// there or not with the drawing's position (on the T-junction at 0.25 the
// shade's overlap with the full render fell from 0.82 to 0.55 with a 1-3 px
// shift). The soft edge of a line wider than a pixel is no such pair (the
// pair it overlaps inwards holds more). Ties go to the first pixel in index
// order.
std::vector<uint8_t> line_pixels(const std::vector<float>& strength, const GridShape& s, float threshold) {
  auto at = [&](int x, int y) {
    return x < 0 || y < 0 || x >= s.width || y >= s.height ? 0.0f : strength[s.index(x, y)];
  };
  std::vector<uint8_t> line(s.size());
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = s.index(x, y);
      const float v = strength[i];
      if (v >= threshold) {
        line[i] = 1;
        continue;
      }
      if (!(v > 0)) continue;
      // The pair of (x, y) and (x + dx, y + dy).
      auto holds_a_crossing = [&](int dx, int dy) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= s.width || ny >= s.height) return false;
        const size_t j = s.index(nx, ny);
        const float w = strength[j];
        if (w >= threshold || v + w < threshold || v < w || (v == w && j < i)) return false;
        return v + w >= v + at(x - dx, y - dy) && v + w >= w + at(nx + dx, ny + dy);
      };
      line[i] = holds_a_crossing(-1, 0) || holds_a_crossing(1, 0) || holds_a_crossing(0, -1) || holds_a_crossing(0, 1);
    }
  return line;
}
}  // namespace

Status estimate_surface(AutoShadeGeometry& out, ConstImageView flats, ConstImageView lines,
                        const AutoShadeOptionalInputs& optional, const AutoShadeGeometryParams& params, int nthreads,
                        const std::function<bool()>& aborted) {
  out = AutoShadeGeometry{};
  if (Status st = validate(params); !st) return st;
  if (!flats.valid()) return Status::bad_input("flats: missing image");
  const Roi frame = flats.bounds();
  if (Status st = check_input(flats, frame, "flats", 3, nthreads); !st) return st;
  if (Status st = check_input(lines, frame, "lines", 1, nthreads); !st) return st;
  if (optional.guides.valid())
    if (Status st = check_input(optional.guides, frame, "guides", 4, nthreads); !st) return st;
  if (optional.hair.valid())
    if (Status st = check_input(optional.hair, frame, "hair", 1, nthreads); !st) return st;
  const GridShape s{frame.width(), frame.height()};
  auto stop = [&] { return aborted && aborted(); };

  // 1. Lines, regions, strokes.
  const std::vector<float> strength = line_strength(lines, params.lines_from);
  const std::vector<uint8_t> line = line_pixels(strength, s, params.line_threshold);
  Regions regions =
      find_regions(flats, line, params.flat_tolerance, params.min_region_pixels, params.flats_alpha_threshold);
  const int colour_regions = regions.count;
  if (params.surfaces == Surfaces::Lines) regions = merge_unstroked_regions(regions, line);
  StrokeSet strokes = trace_stroke_centrelines(s, thin_centrelines(s, line), params.tangent_window);
  find_t_junctions(strokes);
  StrokeSet hair_lines;
  if (optional.hair.valid())
    hair_lines = trace_hair_locks(optional.hair, params.tangent_window);
  if (stop()) return Status::aborted();
  AutoShadeStats& stats = out.stats;
  stats.regions = regions.count;
  stats.colour_regions = colour_regions;
  stats.strokes = int(strokes.strokes.size());
  for (const Stroke& st : strokes.strokes) {
    stats.open_strokes += st.kind == StrokeKind::Open;
    stats.closed_strokes += st.kind == StrokeKind::Closed;
    stats.connected_strokes += st.kind == StrokeKind::Connected;
  }
  stats.t_junctions = int(strokes.t_junctions.size());
  stats.hair_locks = int(hair_lines.strokes.size());

  // 2. Initial vectors.
  InitialVectors iv = assign_initial_vectors(regions, strokes, hair_lines, optional.guides, params);
  stats.constrained_pixels = iv.count;

  // 3. Dense vectors, per region (solve_regions).
  InpaintProblem problem{s, regions.labels, std::move(iv.weight), std::move(iv.n1), std::move(iv.n2)};
  InpaintOptions opt;
  opt.tolerance = params.tolerance;
  opt.max_iterations = params.max_iterations;
  opt.constraint_tolerance = params.constraint_tolerance;
  opt.max_outer = params.max_outer_iterations;
  FieldResult field;
  if (Status st = solve_regions(field, problem, regions.count, params, opt, nthreads, aborted); !st) return st;
  stats.iterations = field.stats.iterations;
  stats.linear_iterations = field.stats.linear_iterations;
  stats.residual = field.stats.residual;
  stats.surface_residual = field.stats.surface_residual;
  stats.converged = field.stats.converged;
  stats.energy = field.stats.energy;

  // 4. Surface: from each region's potential (eq. 4.2's own, eq. 4.1's fitted).
  std::vector<float> height, normals;
  surface_from_potential(height, normals, s, regions.labels, regions.count, field.phi, params.height_scale, nthreads);

  // Outputs.
  write_channels(out.normals, frame, 3, nthreads, [&](size_t i, float* px) {
    for (int c = 0; c < 3; ++c) px[c] = normals[3 * i + size_t(c)];
  });
  write_channels(out.height, frame, 1, nthreads, [&](size_t i, float* px) { px[0] = height[i]; });
  const float ref = params.magnitude > 0 ? params.magnitude : 1.0f;
  write_channels(out.vectors, frame, 3, nthreads, [&](size_t i, float* px) {
    if (regions.labels[i] == kNoRegion) {
      px[0] = px[1] = px[2] = 1.0f;
      return;
    }
    colour_wheel_rgb(float(field.n1[i]), float(field.n2[i]), ref, px);
  });
  if (params.inspection_images) {
    write_channels(out.initial_vectors, frame, 3, nthreads, [&](size_t i, float* px) {
      if (problem.weight[i] > 0) colour_wheel_rgb(problem.n1[i], problem.n2[i], ref, px);
    });
    write_channels(out.region_ids, frame, 1, nthreads, [&](size_t i, float* px) { px[0] = float(regions.labels[i] + 1); });
    write_channels(out.line_mask, frame, 1, nthreads, [&](size_t i, float* px) { px[0] = line[i] ? 1.0f : 0.0f; });
    write_channels(out.field, frame, 2, nthreads, [&](size_t i, float* px) {
      px[0] = float(field.n1[i]);
      px[1] = float(field.n2[i]);
    });
  }
  return Status::ok();
}

}  // namespace celfx::autoshade
