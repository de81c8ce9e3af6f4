// SPDX-License-Identifier: Apache-2.0
// estimate_surface: the steps of autoshade.h in order, and the checks of
// its inputs.
#include "core/autoshade/autoshade.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/autoshade/colour_wheel.h"
#include "core/autoshade/hair_strokes.h"
#include "core/autoshade/initial_vectors.h"
#include "core/autoshade/inpaint.h"
#include "core/autoshade/regions.h"
#include "core/autoshade/strokes.h"
#include "core/autoshade/surface.h"

namespace celfx::autoshade {
namespace {

Status check_finite(ConstImageView v, const char* name) {
  const Roi b = v.bounds();
  for (int y = b.y1; y < b.y2; ++y) {
    const float* p = v.pixel(b.x1, y);
    for (int k = 0, n = b.width() * v.nchannels(); k < n; ++k)
      if (!std::isfinite(p[k]))
        return Status::bad_input(std::string(name) + ": non-finite value at pixel (" + std::to_string(b.x1 + k / v.nchannels()) +
                                 ", " + std::to_string(y) + ")");
  }
  return Status::ok();
}

Status check_input(ConstImageView v, const Roi& frame, const char* name, int min_channels) {
  if (!v.valid()) return Status::bad_input(std::string(name) + ": missing image");
  if (v.bounds() != frame)
    return Status::bad_input(std::string(name) + ": bounds differ from the flats' (every input must have the same size)");
  if (v.nchannels() < min_channels)
    return Status::bad_input(std::string(name) + ": needs at least " + std::to_string(min_channels) + " channels");
  return check_finite(v, name);
}

// The smallest block of the grid holding every region pixel.
struct Crop {
  int x0 = 0, y0 = 0;
  GridShape shape;
};

Crop regions_bounding_box(GridShape s, const std::vector<int32_t>& labels) {
  int x0 = s.width, y0 = s.height, x1 = -1, y1 = -1;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      if (labels[s.index(x, y)] != kNoRegion) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 < 0) return Crop{0, 0, GridShape{1, 1}};
  return Crop{x0, y0, GridShape{x1 - x0 + 1, y1 - y0 + 1}};
}

template <typename T>
std::vector<T> crop_array(const std::vector<T>& a, GridShape s, const Crop& c) {
  std::vector<T> out(c.shape.size());
  for (int y = 0; y < c.shape.height; ++y)
    for (int x = 0; x < c.shape.width; ++x) {
      const size_t i = s.index(c.x0 + x, c.y0 + y);
      out[c.shape.index(x, y)] = i < a.size() ? a[i] : T{};
    }
  return out;
}

InpaintProblem crop_problem(const InpaintProblem& p, const Crop& c) {
  InpaintProblem out{c.shape, crop_array(p.labels, p.shape, c), crop_array(p.weight, p.shape, c),
                     crop_array(p.n1, p.shape, c), crop_array(p.n2, p.shape, c)};
  if (p.shape.size() == 0 || (c.shape.size() == 1 && p.labels[p.shape.index(c.x0, c.y0)] == kNoRegion))
    out.labels.assign(1, kNoRegion);
  return out;
}

// A cropped array back on the whole grid, 0 outside the crop.
void uncrop(std::vector<double>& a, const Crop& c, GridShape s) {
  std::vector<double> out(s.size(), 0.0);
  if (a.size() == c.shape.size())
    for (int y = 0; y < c.shape.height; ++y)
      for (int x = 0; x < c.shape.width; ++x) out[s.index(c.x0 + x, c.y0 + y)] = a[c.shape.index(x, y)];
  a.swap(out);
}

void write_channels(Image& img, const Roi& frame, int nch, const std::function<void(size_t, float*)>& fill) {
  img = Image(frame, nch);
  const GridShape s{frame.width(), frame.height()};
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) fill(s.index(x, y), img.pixel(frame.x1 + x, frame.y1 + y));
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

Status estimate_surface(AutoShadeGeometry& out, ConstImageView flats, ConstImageView lines,
                        const AutoShadeOptionalInputs& optional, const AutoShadeGeometryParams& params, int nthreads,
                        const std::function<bool()>& aborted) {
  out = AutoShadeGeometry{};
  if (Status st = validate(params); !st) return st;
  if (!flats.valid()) return Status::bad_input("flats: missing image");
  const Roi frame = flats.bounds();
  if (Status st = check_input(flats, frame, "flats", 3); !st) return st;
  if (Status st = check_input(lines, frame, "lines", 1); !st) return st;
  if (optional.guides.valid())
    if (Status st = check_input(optional.guides, frame, "guides", 4); !st) return st;
  if (optional.hair.valid())
    if (Status st = check_input(optional.hair, frame, "hair", 1); !st) return st;
  const GridShape s{frame.width(), frame.height()};
  auto stop = [&] { return aborted && aborted(); };

  // 1. Lines, regions, strokes.
  const std::vector<float> strength = line_strength(lines, params.lines_from);
  std::vector<uint8_t> line(s.size());
  for (size_t i = 0; i < s.size(); ++i) line[i] = strength[i] >= params.line_threshold;
  const Regions regions =
      find_regions(flats, line, params.flat_tolerance, params.min_region_pixels, params.flats_alpha_threshold);
  StrokeSet strokes = trace_stroke_centrelines(s, thin_centrelines(s, line), params.tangent_window);
  find_t_junctions(strokes);
  StrokeSet hair_lines;
  if (optional.hair.valid())
    hair_lines = trace_hair_locks(optional.hair, params.tangent_window);
  if (stop()) return Status::aborted();
  AutoShadeStats& stats = out.stats;
  stats.regions = regions.count;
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

  // 3. Dense vectors, on the bounding box of the regions only (a character
  // often covers a small part of the frame).
  InpaintProblem problem{s, regions.labels, std::move(iv.weight), std::move(iv.n1), std::move(iv.n2)};
  const Crop crop = regions_bounding_box(s, regions.labels);
  const InpaintProblem cropped = crop_problem(problem, crop);
  InpaintOptions opt;
  opt.tolerance = params.tolerance;
  opt.max_iterations = params.max_iterations;
  opt.constraint_tolerance = params.constraint_tolerance;
  opt.max_outer = params.max_outer_iterations;
  InpaintResult field;
  Status st = params.model == InpaintModel::H1 ? inpaint_h1(field, cropped, opt, nthreads, aborted)
                                               : inpaint_divergence_free(field, cropped, opt, nthreads, aborted);
  if (!st) return st;
  stats.iterations = field.iterations;
  stats.linear_iterations = field.linear_iterations;
  stats.residual = field.residual;
  stats.converged = field.converged;
  stats.energy = field.energy;

  // 4. Surface: eq. 4.2 has its potential already; eq. 4.1's field is fitted.
  if (field.phi.empty()) {
    const Multigrid laplacian(region_laplacian(cropped.shape, cropped.labels));
    const SolveReport r = fit_potential(field.phi, laplacian, cropped.labels, field.n1, field.n2, params.tolerance,
                                        params.max_iterations, nthreads, aborted);
    if (stop()) return Status::aborted();
    stats.surface_residual = r.relative_residual;
    stats.linear_iterations += r.iterations;
  }
  uncrop(field.n1, crop, s);
  uncrop(field.n2, crop, s);
  uncrop(field.phi, crop, s);
  std::vector<float> height, normals;
  surface_from_potential(height, normals, s, regions.labels, regions.count, field.phi, params.height_scale, nthreads);

  // Outputs.
  write_channels(out.normals, frame, 3, [&](size_t i, float* px) {
    for (int c = 0; c < 3; ++c) px[c] = normals[3 * i + size_t(c)];
  });
  write_channels(out.height, frame, 1, [&](size_t i, float* px) { px[0] = height[i]; });
  const float ref = params.magnitude > 0 ? params.magnitude : 1.0f;
  write_channels(out.vectors, frame, 3, [&](size_t i, float* px) {
    if (regions.labels[i] == kNoRegion) {
      px[0] = px[1] = px[2] = 1.0f;
      return;
    }
    colour_wheel_rgb(float(field.n1[i]), float(field.n2[i]), ref, px);
  });
  write_channels(out.initial_vectors, frame, 3, [&](size_t i, float* px) {
    if (problem.weight[i] > 0) colour_wheel_rgb(problem.n1[i], problem.n2[i], ref, px);
  });
  write_channels(out.region_ids, frame, 1, [&](size_t i, float* px) { px[0] = float(regions.labels[i] + 1); });
  write_channels(out.line_mask, frame, 1, [&](size_t i, float* px) { px[0] = line[i] ? 1.0f : 0.0f; });
  write_channels(out.field, frame, 2, [&](size_t i, float* px) {
    px[0] = float(field.n1[i]);
    px[1] = float(field.n2[i]);
  });
  return Status::ok();
}

}  // namespace celfx::autoshade
