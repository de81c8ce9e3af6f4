// SPDX-License-Identifier: Apache-2.0
#include "plugins/AutoShade/geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/algo/parallel.h"
#include "core/toon/toon.h"
#include "plugins/AutoShade/schema.h"
#if CELFX_HAVE_AUTOSHADE_CORE
#include "core/autoshade/autoshade.h"
#endif

namespace celfx::autoshade_node {

GeometryParams geometry_params(const ParamValues& v) {
  GeometryParams p;
  p.lines_from = v.choice(kLinesFrom);
  p.line_threshold = v.real(kLineThreshold);
  p.tolerance = v.real(kTolerance);
  p.min_region = v.integer(kMinRegion);
  p.surfaces = v.choice(kSurfaces);
  p.model = v.choice(kModel);
  p.pattern = v.choice(kPattern);
  p.interior = v.choice(kInterior);
  p.magnitude = v.real(kMagnitude);
  p.rotation_deg = v.real(kRotation);
  p.interior_magnitude = v.real(kInteriorMagnitude);
  p.tjunction_damping = v.real(kTJunctionDamping);
  p.tjunction_radius = v.real(kTJunctionRadius);
  p.guide_magnitude = v.real(kGuideMagnitude);
  p.hair_magnitude = v.real(kHairMagnitude);
  p.fidelity = v.real(kFidelity);
  p.height_scale = v.real(kHeightScale);
  return p;
}

std::vector<double> geometry_params_key(const GeometryParams& p) {
  return {double(p.lines_from), p.line_threshold,     p.tolerance,         double(p.min_region),
          double(p.model),      double(p.pattern),    double(p.interior),  p.magnitude,
          p.rotation_deg,       p.interior_magnitude, p.tjunction_damping, p.tjunction_radius,
          p.guide_magnitude,    p.hair_magnitude,     p.fidelity,          p.height_scale,
          double(p.surfaces)};
}

void lines_layer(Image& dst, ConstImageView lines, int lines_from) {
  dst = Image(lines.bounds(), 4);
  const Roi& b = lines.bounds();
  bool alpha = lines_from == kLinesAlpha;
  if (lines_from == kLinesAuto) {
    for (int y = b.y1; y < b.y2 && !alpha; ++y)
      for (int x = b.x1; x < b.x2; ++x)
        if (lines.pixel(x, y)[3] < 1.0f) { alpha = true; break; }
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

#if CELFX_HAVE_AUTOSHADE_CORE
autoshade::AutoShadeGeometryParams core_params(const GeometryParams& p) {
  autoshade::AutoShadeGeometryParams c;
  c.flat_tolerance = float(p.tolerance);
  c.min_region_pixels = p.min_region;
  c.surfaces = p.surfaces == kSurfacesColourRegions ? autoshade::Surfaces::ColourRegions : autoshade::Surfaces::Lines;
  c.lines_from = p.lines_from == kLinesAlpha       ? autoshade::LinesFrom::Alpha
                 : p.lines_from == kLinesLuminance ? autoshade::LinesFrom::Luminance
                                                   : autoshade::LinesFrom::Auto;
  c.line_threshold = float(p.line_threshold);
  c.magnitude = float(p.magnitude);
  c.rotation_deg = float(p.rotation_deg);
  c.pattern = p.pattern == kPatternRampUp     ? autoshade::MagnitudePattern::RampUp
              : p.pattern == kPatternRampDown ? autoshade::MagnitudePattern::RampDown
              : p.pattern == kPatternTaper    ? autoshade::MagnitudePattern::Taper
                                              : autoshade::MagnitudePattern::Constant;
  c.interior = p.interior == kInteriorParallel ? autoshade::InteriorStrokes::Parallel
               : p.interior == kInteriorIgnore ? autoshade::InteriorStrokes::Ignore
                                               : autoshade::InteriorStrokes::Perpendicular;
  c.interior_magnitude = float(p.interior_magnitude);
  c.tjunction_damping = float(p.tjunction_damping);
  c.tjunction_radius = float(p.tjunction_radius);
  c.guide_magnitude = float(p.guide_magnitude);
  c.hair_magnitude = float(p.hair_magnitude);
  c.model = p.model == kModelHarmonic ? autoshade::InpaintModel::H1 : autoshade::InpaintModel::DivergenceFree;
  c.fidelity = float(p.fidelity);
  c.height_scale = float(p.height_scale);
  return c;
}
#endif

// The surface from the line art: core/autoshade (regions, initial vectors,
// vector inpainting, integration).
Status solve_surface(Geometry& g, const GeometryInputs& in, const GeometryParams& p, int nthreads,
                     const std::function<bool()>& aborted) {
#if CELFX_HAVE_AUTOSHADE_CORE
  autoshade::AutoShadeGeometry geo;
  autoshade::AutoShadeOptionalInputs opt;
  opt.guides = in.guides;
  opt.hair = in.hair;
  autoshade::AutoShadeGeometryParams cp = core_params(p);
  cp.inspection_images = false;  // the node shows normals, height and vectors only
  if (Status s = autoshade::validate(cp); !s) return Status::bad_param(s.message());
  if (Status s = autoshade::estimate_surface(geo, in.flats, in.lines, opt, cp, nthreads, aborted); !s) return s;
  g.normals = std::move(geo.normals);
  g.height = std::move(geo.height);
  // The orientation map of the inpainted vectors, over the character.
  const Roi& b = in.flats.bounds();
  g.vectors = Image(b, 4);
  parallel_for(b.y1, b.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = b.x1; x < b.x2; ++x) {
        const float a = std::clamp(in.flats.pixel(x, y)[3], 0.0f, 1.0f);
        const float* c = geo.vectors.pixel(x, y);
        float* d = g.vectors.pixel(x, y);
        for (int k = 0; k < 3; ++k) d[k] = c[k] * a;
        d[3] = a;
      }
  });
  return Status::ok();
#else
  (void)g, (void)in, (void)p, (void)nthreads, (void)aborted;
  return Status::error("built without the surface solver (core/autoshade): connect a Normals clip");
#endif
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
  if (in.normals.valid() || g.vectors.empty()) orientation_layer(g, in.flats, nthreads);
  return Status::ok();
}

}  // namespace celfx::autoshade_node
