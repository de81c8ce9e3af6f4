// SPDX-License-Identifier: Apache-2.0
#include "plugins/AutoShade/geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/algo/parallel.h"
#include "core/toon/toon.h"
#include "plugins/AutoShade/schema.h"

namespace celfx::autoshade_node {

GeometryParams geometry_params(const ParamValues& v) {
  GeometryParams p;
  p.lines_from = v.choice(kLinesFrom);
  p.tolerance = v.real(kTolerance);
  p.model = v.choice(kModel);
  p.magnitude = v.real(kMagnitude);
  p.rotation_deg = v.real(kRotation);
  p.guide_magnitude = v.real(kGuideMagnitude);
  p.hair_magnitude = v.real(kHairMagnitude);
  p.height_scale = v.real(kHeightScale);
  return p;
}

std::vector<double> geometry_params_key(const GeometryParams& p) {
  return {double(p.lines_from), p.tolerance,       double(p.model),  p.magnitude,
          p.rotation_deg,       p.guide_magnitude, p.hair_magnitude, p.height_scale};
}

void lines_layer(Image& dst, ConstImageView lines, int lines_from) {
  dst = Image(lines.bounds(), 4);
  const Roi& b = lines.bounds();
  bool alpha = lines_from == kLinesAlpha;
  if (lines_from == kLinesAuto) {
    for (int y = b.y1; y < b.y2 && !alpha; ++y)
      for (int x = b.x1; x < b.x2; ++x)
        if (lines.pixel(x, y)[3] < 0.999f) { alpha = true; break; }
  }
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float* s = lines.pixel(x, y);
      float* d = dst.pixel(x, y);
      if (alpha) {
        for (int c = 0; c < 4; ++c) d[c] = std::isfinite(s[c]) ? s[c] : 0.0f;
        d[3] = std::clamp(d[3], 0.0f, 1.0f);
      } else {
        const float a = s[3] > 0 ? s[3] : 1.0f;
        const float luma = (0.2126f * s[0] + 0.7152f * s[1] + 0.0722f * s[2]) / a;
        d[3] = std::isfinite(luma) ? std::clamp(1.0f - luma, 0.0f, 1.0f) : 0.0f;
      }
    }
}

namespace {

// Unit normals from a Normals clip over the flats' coverage; the rest faces
// the viewer.
Status normals_from_clip(Geometry& g, const GeometryInputs& in, int nthreads) {
  const Roi& b = in.flats.bounds();
  g.normals = Image(b, 3);
  g.height = Image(b, 1);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float* s = in.normals.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(s[c]))
          return Status::bad_input("Normals: non-finite value at pixel (" + std::to_string(x) + ", " +
                                   std::to_string(y) + ")");
    }
  parallel_for(b.y1, b.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = b.x1; x < b.x2; ++x) {
        const float* s = in.normals.pixel(x, y);
        float* d = g.normals.pixel(x, y);
        const double l = std::sqrt(double(s[0]) * s[0] + double(s[1]) * s[1] + double(s[2]) * s[2]);
        const bool inside = in.flats.pixel(x, y)[3] > 0 && l > 1e-6;
        d[0] = inside ? float(s[0] / l) : 0.0f;
        d[1] = inside ? float(s[1] / l) : 0.0f;
        d[2] = inside ? float(s[2] / l) : 1.0f;
      }
  });
  return Status::ok();
}

bool any_coverage(ConstImageView flats) {
  const Roi& b = flats.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x)
      if (flats.pixel(x, y)[3] > 0) return true;
  return false;
}

// The surface from the line art: core/autoshade (regions, initial vectors,
// vector inpainting, integration).
Status solve_surface(Geometry& g, const GeometryInputs& in, const GeometryParams& p, int nthreads,
                     const std::function<bool()>& aborted) {
  (void)g, (void)in, (void)p, (void)nthreads, (void)aborted;
  return Status::error("the surface solver (core/autoshade) is not built yet: connect a Normals clip");
}

void orientation_layer(Geometry& g, ConstImageView flats, int nthreads) {
  const Roi& b = g.normals.bounds();
  g.vectors = Image(b, 4);
  parallel_for(b.y1, b.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = b.x1; x < b.x2; ++x) {
        const float a = std::clamp(flats.pixel(x, y)[3], 0.0f, 1.0f);
        const float* n = g.normals.pixel(x, y);
        const auto c = toon::orientation_colour(n[0], n[1]);
        float* d = g.vectors.pixel(x, y);
        for (int k = 0; k < 3; ++k) d[k] = c[size_t(k)] * a;
        d[3] = a;
      }
  });
}

}  // namespace

Status solve_geometry(Geometry& g, const GeometryInputs& in, const GeometryParams& p, int nthreads,
                      const std::function<bool()>& aborted) {
  if (in.lines.valid()) lines_layer(g.lines, in.lines, p.lines_from);
  else g.lines = Image(in.flats.bounds(), 4);
  if (in.normals.valid()) {
    if (Status s = normals_from_clip(g, in, nthreads); !s) return s;
  } else if (!any_coverage(in.flats)) {
    // No character: no surface to solve; N faces the viewer, height 0.
    g.normals = Image(in.flats.bounds(), 3);
    g.height = Image(in.flats.bounds(), 1);
    for (int y = g.normals.bounds().y1; y < g.normals.bounds().y2; ++y)
      for (int x = g.normals.bounds().x1; x < g.normals.bounds().x2; ++x) g.normals.pixel(x, y)[2] = 1.0f;
  } else {
    if (Status s = solve_surface(g, in, p, nthreads, aborted); !s) return s;
  }
  orientation_layer(g, in.flats, nthreads);
  return Status::ok();
}

}  // namespace celfx::autoshade_node
