// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small synthetic drawings for the AutoShade core tests: flats and line art
// painted from implicit shapes, antialiased where a test needs it.
#include <cmath>
#include <functional>

#include "core/image/image.h"

namespace celfx::autoshade::testing {

// RGBA image of size w x h, colour(x, y, rgba) called at pixel centres.
inline Image paint(int w, int h, const std::function<void(float, float, float*)>& colour) {
  Image img(Roi(0, 0, w, h), 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) colour(float(x) + 0.5f, float(y) + 0.5f, img.pixel(x, y));
  return img;
}

// Flats of one disc (opaque, colour c) on transparent.
inline Image disc_flats(int size, float cx, float cy, float r, const float c[3]) {
  return paint(size, size, [=](float x, float y, float* p) {
    const bool in = std::hypot(x - cx, y - cy) <= r;
    for (int k = 0; k < 3; ++k) p[k] = in ? c[k] : 0.0f;
    p[3] = in ? 1.0f : 0.0f;
  });
}

// Black line art in alpha: pixels within half_width of the curve dist(x, y) = 0.
inline Image line_art(int w, int h, float half_width, const std::function<float(float, float)>& dist) {
  return paint(w, h, [=](float x, float y, float* p) {
    const float a = std::clamp(half_width + 0.5f - std::abs(dist(x, y)), 0.0f, 1.0f);
    p[0] = p[1] = p[2] = 0.0f;
    p[3] = a;
  });
}

inline float circle_distance(float x, float y, float cx, float cy, float r) { return std::hypot(x - cx, y - cy) - r; }

}  // namespace celfx::autoshade::testing
