// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/initial_vectors.h"

#include <algorithm>
#include <cmath>

#include "core/autoshade/colour_wheel.h"

namespace celfx::autoshade {
namespace {

constexpr float kPi = 3.14159265358979f;
// Half-size of the window whose region pixels tell which side is outside.
constexpr int kSideRadius = 3;
// Reach of the nearest-centreline map: a boundary pixel lies at most about
// half a line width from the centreline.
constexpr int kStrokeReach = 6;

struct Rotation {
  float c, s;
  void apply(float& x, float& y) const {
    const float rx = c * x - s * y, ry = s * x + c * y;
    x = rx;
    y = ry;
  }
};

// Sign (+1 / -1) that turns the left normal of a stroke toward its convex
// side: a stroke turning left (counter-clockwise) has its centre of
// curvature on the left.
float convex_side(const Stroke& st) {
  double turning = 0;
  for (size_t k = 1; k < st.tangents.size(); ++k)
    turning += double(st.tangents[k - 1][0]) * st.tangents[k][1] - double(st.tangents[k - 1][1]) * st.tangents[k][0];
  return turning > 1e-3 ? -1.0f : 1.0f;  // straight: right of the direction of travel
}

// Sign that makes a stroke's tangents point down the image on the whole.
float downward(const Stroke& st) {
  double sy = 0;
  for (const auto& t : st.tangents) sy += t[1];
  return sy > 0 ? -1.0f : 1.0f;
}

}  // namespace

float stroke_end_factor(const Stroke& st, size_t p, float fade) {
  if (st.kind == StrokeKind::Closed || p >= st.arc.size()) return 1.0f;
  const float len = st.length(), f = std::min(fade, 0.5f * len);
  if (!(f > 0)) return 1.0f;
  float d = len;  // distance along the stroke to its nearest free end
  if (st.start_junction < 0) d = std::min(d, st.arc[p]);
  if (st.end_junction < 0) d = std::min(d, len - st.arc[p]);
  return std::min(1.0f, d / f);
}

float magnitude_pattern(MagnitudePattern pattern, float s) {
  s = std::clamp(s, 0.0f, 1.0f);
  switch (pattern) {
    case MagnitudePattern::Constant: return 1.0f;
    case MagnitudePattern::RampUp: return s;
    case MagnitudePattern::RampDown: return 1.0f - s;
    case MagnitudePattern::Taper: return std::sin(kPi * s);
  }
  return 1.0f;
}

std::vector<std::vector<float>> tjunction_damping(const StrokeSet& set, float damping, float radius) {
  std::vector<std::vector<float>> f(set.strokes.size());
  for (size_t k = 0; k < set.strokes.size(); ++k) f[k].assign(set.strokes[k].points.size(), 1.0f);
  if (!(radius > 0) || !(damping > 0)) return f;
  for (const TJunction& t : set.t_junctions) {
    const Stroke& st = set.strokes[size_t(t.stem)];
    const float len = st.length();
    for (size_t p = 0; p < st.points.size(); ++p) {
      const float d = t.stem_starts_here ? st.arc[p] : len - st.arc[p];
      if (d < radius) f[size_t(t.stem)][p] = std::min(f[size_t(t.stem)][p], 1.0f - damping * (1.0f - d / radius));
    }
  }
  return f;
}

InitialVectors assign_initial_vectors(const Regions& regions, const StrokeSet& strokes, const StrokeSet& hair_lines,
                                      ConstImageView guides, const AutoShadeGeometryParams& params) {
  const GridShape s = regions.shape;
  const std::vector<int32_t>& label = regions.labels;
  InitialVectors iv;
  iv.n1.assign(s.size(), 0.0f);
  iv.n2.assign(s.size(), 0.0f);
  iv.weight.assign(s.size(), 0.0f);
  const float w_gamma = 0.5f * params.fidelity;
  const float a = params.rotation_deg * (kPi / 180.0f);
  const Rotation rot{std::cos(a), std::sin(a)};
  const StrokePointMap near = map_nearest_stroke_points(s, strokes, kStrokeReach);
  const auto damp = tjunction_damping(strokes, params.tjunction_damping, params.tjunction_radius);
  auto stroke_factor = [&](int k, int p) {
    const Stroke& st = strokes.strokes[size_t(k)];
    const float frac = st.length() > 0 ? st.arc[size_t(p)] / st.length() : 0.0f;
    return magnitude_pattern(params.pattern, frac) * damp[size_t(k)][size_t(p)];
  };
  auto set = [&](size_t i, float x, float y) {
    if (iv.weight[i] == 0.0f) ++iv.count;
    iv.n1[i] = x;
    iv.n2[i] = y;
    iv.weight[i] = w_gamma;
  };
  auto region_at = [&](int x, int y) { return s.contains(x, y) ? label[s.index(x, y)] : kNoRegion; };

  // Region boundaries: occluding contours.
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = s.index(x, y);
      const int32_t r = label[i];
      if (r == kNoRegion) continue;
      bool boundary = false;
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (s.contains(nx, ny) && label[s.index(nx, ny)] != r) boundary = true;
      }
      if (!boundary) continue;
      // Outward: away from the centroid of the region's nearby pixels.
      float ox = 0, oy = 0;
      for (int wy = -kSideRadius; wy <= kSideRadius; ++wy)
        for (int wx = -kSideRadius; wx <= kSideRadius; ++wx)
          if (region_at(x + wx, y + wy) == r) {
            ox -= float(wx);
            oy -= float(wy);
          }
      const float olen = std::hypot(ox, oy);
      if (!(olen > 0)) continue;  // no side to point to (a region one pixel wide)
      ox /= olen;
      oy /= olen;
      float vx = ox, vy = oy, factor = 1.0f;
      if (near.stroke[i] >= 0) {
        const auto& t = strokes.strokes[size_t(near.stroke[i])].tangents[size_t(near.point[i])];
        float nx = -t[1], ny = t[0];
        const float side = nx * ox + ny * oy;
        // The centreline's normal, turned outward; where it runs across the
        // boundary (a line ending on a region edge) the outward direction is
        // the better guess.
        if (std::abs(side) >= 0.5f) {
          if (side < 0) {
            nx = -nx;
            ny = -ny;
          }
          vx = nx;
          vy = ny;
        }
        factor = stroke_factor(near.stroke[i], near.point[i]);
      }
      vx *= params.magnitude * factor;
      vy *= params.magnitude * factor;
      rot.apply(vx, vy);
      set(i, vx, vy);
    }

  // Interior strokes and hair-lock centrelines.
  auto interior = [&](int x, int y, int32_t r) {
    for (int wy = -2; wy <= 2; ++wy)
      for (int wx = -2; wx <= 2; ++wx)
        if (region_at(x + wx, y + wy) != r) return false;
    return true;
  };
  if (params.interior != InteriorStrokes::Ignore)
    for (int k = 0; k < int(strokes.strokes.size()); ++k) {
      const Stroke& st = strokes.strokes[size_t(k)];
      const float perp = convex_side(st), along = downward(st);
      for (int p = 0; p < int(st.points.size()); ++p) {
        const int x = st.points[size_t(p)][0], y = st.points[size_t(p)][1];
        const size_t i = s.index(x, y);
        if (label[i] == kNoRegion || iv.weight[i] > 0 || !interior(x, y, label[i])) continue;
        const auto& t = st.tangents[size_t(p)];
        float vx, vy;
        if (params.interior == InteriorStrokes::Perpendicular) {
          vx = -t[1] * perp;
          vy = t[0] * perp;
        } else {
          vx = t[0] * along;
          vy = t[1] * along;
        }
        const float m = params.interior_magnitude * stroke_factor(k, p) * stroke_end_factor(st, size_t(p), kFreeEndFade);
        vx *= m;
        vy *= m;
        rot.apply(vx, vy);
        set(i, vx, vy);
      }
    }
  for (const Stroke& st : hair_lines.strokes) {
    const float along = 1.0f;  // root to tip, as traced (hair_strokes.h)
    for (size_t p = 0; p < st.points.size(); ++p) {
      const int x = st.points[p][0], y = st.points[p][1];
      const size_t i = s.index(x, y);
      if (label[i] == kNoRegion || !interior(x, y, label[i])) continue;
      set(i, st.tangents[p][0] * along * params.hair_magnitude, st.tangents[p][1] * along * params.hair_magnitude);
    }
  }

  // Guides replace whatever is under them.
  if (guides.valid()) {
    const Roi b = guides.bounds();
    const int nch = guides.nchannels();
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t i = s.index(x, y);
        if (label[i] == kNoRegion) continue;
        const float* g = guides.pixel(b.x1 + x, b.y1 + y);
        const float alpha = g[nch - 1];
        float dx, dy;
        if (!(alpha > 0) || nch < 4 || !colour_wheel_direction(g, dx, dy)) continue;
        set(i, dx * alpha * params.guide_magnitude, dy * alpha * params.guide_magnitude);
      }
  }
  return iv;
}

}  // namespace celfx::autoshade
