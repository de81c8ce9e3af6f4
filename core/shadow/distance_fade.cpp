// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/distance_fade.h"

#include <algorithm>
#include <cmath>

#include "core/algo/parallel.h"

namespace celfx::shadow {

double distance_fade_factor(double d, double range_start, double range_end, double tip_fade) {
  const double tip = 1.0 - std::clamp(std::isfinite(tip_fade) ? tip_fade : 0.0, 0.0, 1.0);
  if (!std::isfinite(d)) return tip;
  if (d <= range_start) return 1.0;
  if (!(range_end > range_start) || d >= range_end) return tip;
  const double t = (d - range_start) / (range_end - range_start);
  return 1.0 + t * (tip - 1.0);
}

Status distance_fade(ImageView dst, ConstImageView shadow, ConstImageView distance, int distance_channel,
                     double range_start, double range_end, double tip_fade, Roi roi, int nthreads) {
  if (!dst.valid() || dst.nchannels() != 1)
    return Status::bad_input("distance_fade: the destination must be a matte (1 channel)");
  if (shadow.valid() && shadow.nchannels() != 1)
    return Status::bad_input("distance_fade: the shadow must be a matte (1 channel)");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("distance_fade: roi outside the destination");
  if (distance.valid() && (distance_channel < 0 || distance_channel >= distance.nchannels()))
    return Status::bad_input("distance_fade: distance channel out of range");
  if (!std::isfinite(range_start) || !std::isfinite(range_end) || !std::isfinite(tip_fade))
    return Status::bad_param("distance_fade: range and tip fade must be finite");
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = roi.x1; x < roi.x2; ++x) {
        const float s = shadow.valid() ? shadow.sample(x, y, 0) : 0.0f;
        const float d = distance.valid() ? distance.sample(x, y, distance_channel) : 0.0f;
        *dst.pixel(x, y) = s == 0.0f ? 0.0f : float(s * distance_fade_factor(d, range_start, range_end, tip_fade));
      }
  });
  return Status::ok();
}

}  // namespace celfx::shadow
