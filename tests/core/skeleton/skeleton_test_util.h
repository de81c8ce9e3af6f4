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

}  // namespace celfx::skeleton::testing
