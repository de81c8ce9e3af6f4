// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small builders and measures shared by the core/shadow tests.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include "core/image/image.h"
#include "core/shadow/scene.h"

namespace celfx::shadow::testing {

/// A 1-channel alpha over `bounds`, 1 inside `box`, 0 elsewhere.
inline Image box_alpha(const Roi& bounds, const Roi& box, float value = 1.0f) {
  Image a(bounds, 1);
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x)
      if (box.contains(x, y)) a.pixel(x, y)[0] = value;
  return a;
}

/// A standing figure: an ellipse body of half-axes (rx, ry) whose bottom
/// touches y = feet, centred on x = cx, antialiased by 4x4 supersampling.
inline Image figure_alpha(const Roi& bounds, double cx, double feet, double rx, double ry, int nch = 1) {
  Image a(bounds, nch);
  const double cy = feet + ry;
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x) {
      int in = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const double px = x + (i + 0.5) / 4, py = y + (j + 0.5) / 4;
          const double u = (px - cx) / rx, v = (py - cy) / ry;
          in += u * u + v * v <= 1.0;
        }
      a.pixel(x, y)[nch - 1] = float(in) / 16.0f;
      for (int c = 0; c + 1 < nch; ++c) a.pixel(x, y)[c] = 0.5f * a.pixel(x, y)[nch - 1];
    }
  return a;
}

/// An orthographic camera looking down by `elevation_deg`.
inline Camera ortho(double elevation_deg) {
  Camera c;
  c.fov_deg = 0;
  c.elevation_deg = elevation_deg;
  return c;
}

inline Light point_light(double x, double y, double z) {
  Light l;
  l.kind = LightKind::Point;
  l.position = {x, y, z};
  return l;
}

inline Light directional_light(double x, double y, double z) {
  Light l;
  l.kind = LightKind::Directional;
  l.position = {x, y, z};
  return l;
}

/// The smallest box holding every pixel of channel c above `threshold`.
inline Roi support_of(const Image& img, int c = 0, float threshold = 0.0f) {
  Roi r;
  const Roi b = img.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x)
      if (img.pixel(x, y)[c] > threshold) r = roi_union(r, Roi(x, y, x + 1, y + 1));
  return r;
}

/// The mass-weighted centroid of channel c.
inline std::array<double, 2> centroid_of(const Image& img, int c = 0) {
  double m = 0, sx = 0, sy = 0;
  const Roi b = img.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const double v = img.pixel(x, y)[c];
      m += v;
      sx += v * (x + 0.5);
      sy += v * (y + 0.5);
    }
  return {m > 0 ? sx / m : 0.0, m > 0 ? sy / m : 0.0};
}

inline double mass_of(const Image& img, int c = 0) {
  double m = 0;
  const Roi b = img.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) m += img.pixel(x, y)[c];
  return m;
}

inline bool all_finite(const Image& img) {
  const size_t n = img.npixels_bytes() / sizeof(float);
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(img.data()[i])) return false;
  return true;
}

inline bool same_pixels(const Image& a, const Image& b) {
  return a.bounds() == b.bounds() && a.nchannels() == b.nchannels() &&
         std::memcmp(a.data(), b.data(), a.npixels_bytes()) == 0;
}

/// Pixels of `whole` over `r` compared bitwise with `part` (whose bounds hold r).
inline bool same_pixels_over(const Image& whole, const Image& part, const Roi& r) {
  for (int y = r.y1; y < r.y2; ++y)
    if (std::memcmp(whole.pixel(r.x1, y), part.pixel(r.x1, y), size_t(r.width()) * whole.nchannels() * sizeof(float)))
      return false;
  return true;
}

/// Width of the 10%-90% ramp of `profile` (rising), by linear interpolation.
inline double ramp_10_90(const std::vector<double>& profile) {
  double x10 = -1, x90 = -1;
  for (size_t i = 1; i < profile.size(); ++i) {
    const double a = profile[i - 1], b = profile[i];
    if (x10 < 0 && a < 0.1 && b >= 0.1) x10 = double(i - 1) + (0.1 - a) / (b - a);
    if (x90 < 0 && a < 0.9 && b >= 0.9) x90 = double(i - 1) + (0.9 - a) / (b - a);
  }
  return x90 - x10;
}

}  // namespace celfx::shadow::testing
