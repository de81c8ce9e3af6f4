// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/opacity.h"

#include <algorithm>
#include <cmath>

namespace celfx::shadow {

double distance_opacity(double initial_opacity, double lowest_row, double ground_level, double top) {
  if (!std::isfinite(initial_opacity) || !std::isfinite(lowest_row) || !std::isfinite(ground_level) ||
      !std::isfinite(top))
    return 0.0;
  const double iv = std::clamp(initial_opacity, 0.0, 1.0);
  const double rise = lowest_row - ground_level;
  double d = 0;
  if (top > ground_level)
    d = std::clamp(rise / (top - ground_level), 0.0, 1.0);
  else
    d = rise > 0 ? 1.0 : 0.0;
  return iv * (1.0 - d);
}

}  // namespace celfx::shadow
