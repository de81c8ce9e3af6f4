// SPDX-License-Identifier: Apache-2.0
#pragma once
// Masks drawn from implicit shapes, for the skeleton tests.
#include <functional>

#include "core/image/image.h"
#include "core/skeleton/polyline.h"

namespace celfx::skeleton::testing {

/// A one-channel mask over `bounds`: 1 where inside(centre of the pixel).
inline Image mask_of(const Roi& bounds, const std::function<bool(double, double)>& inside) {
  Image img(bounds, 1);
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x) img.pixel(x, y)[0] = inside(x + 0.5, y + 0.5) ? 1.0f : 0.0f;
  return img;
}

/// The same antialiased: each pixel's coverage by `inside`, sampled on an
/// n x n grid within the pixel (an analytic edge to 1 / n^2 of a pixel).
inline Image coverage_of(const Roi& bounds, const std::function<bool(double, double)>& inside, int n = 16) {
  Image img(bounds, 1);
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x) {
      int hits = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) hits += inside(x + (i + 0.5) / n, y + (j + 0.5) / n) ? 1 : 0;
      img.pixel(x, y)[0] = float(hits) / float(n * n);
    }
  return img;
}

}  // namespace celfx::skeleton::testing
