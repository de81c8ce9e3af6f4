// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/image_lag.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/algo/parallel.h"
#include "core/shadow/bilinear.h"

namespace celfx::shadow {
namespace {

constexpr int kMaxRepetitions = 1000;

// The shift of the last copy, (dx, dy) = step * T * u; false when there is no lag.
bool lag_shift(double dir_x, double dir_y, double step, int repetitions, double& ux, double& uy) {
  const double len = std::hypot(dir_x, dir_y);
  if (!(len > 0) || !std::isfinite(len) || !std::isfinite(step) || step == 0 || repetitions <= 0) return false;
  ux = dir_x / len * step;
  uy = dir_y / len * step;
  return true;
}

Roi swept(const Roi& r, double dx, double dy) {
  const Roi moved(int(std::floor(r.x1 + dx)) - 1, int(std::floor(r.y1 + dy)) - 1, int(std::ceil(r.x2 + dx)) + 1,
                  int(std::ceil(r.y2 + dy)) + 1);
  return roi_union(r, moved);
}

}  // namespace

Roi image_lag_source_region(const Roi& roi, double dir_x, double dir_y, double step, int repetitions) {
  double ux = 0, uy = 0;
  if (roi.empty() || !lag_shift(dir_x, dir_y, step, repetitions, ux, uy)) return roi;
  return swept(roi, -ux * repetitions, -uy * repetitions);
}

Roi image_lag_extent(const Roi& shadow_bounds, double dir_x, double dir_y, double step, int repetitions) {
  double ux = 0, uy = 0;
  if (shadow_bounds.empty() || !lag_shift(dir_x, dir_y, step, repetitions, ux, uy)) return shadow_bounds;
  return swept(shadow_bounds, ux * repetitions, uy * repetitions);
}

Status image_lag(ImageView dst, ConstImageView shadow, double dir_x, double dir_y, double step, int repetitions,
                 double fade, Roi roi, int nthreads) {
  if (!dst.valid() || dst.nchannels() != 1)
    return Status::bad_input("image_lag: the destination must be a matte (1 channel)");
  if (shadow.valid() && shadow.nchannels() != 1)
    return Status::bad_input("image_lag: the shadow must be a matte (1 channel)");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("image_lag: roi outside the destination");
  if (!std::isfinite(dir_x) || !std::isfinite(dir_y) || !std::isfinite(step))
    return Status::bad_param("image_lag: direction and step must be finite");
  if (repetitions < 0 || repetitions > kMaxRepetitions)
    return Status::bad_param("image_lag: repetitions " + std::to_string(repetitions) + " outside [0, 1000]");
  if (!(fade >= 0 && fade <= 1)) return Status::bad_param("image_lag: fade must be in [0, 1]");
  double ux = 0, uy = 0;
  const int reps = lag_shift(dir_x, dir_y, step, repetitions, ux, uy) ? repetitions : 0;
  std::vector<float> weight(size_t(reps) + 1);
  for (int k = 0; k <= reps; ++k) weight[size_t(k)] = float(std::pow(fade, k));
  const BilinearSampler s(shadow, 0);
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* d = dst.pixel(roi.x1, y);
      for (int x = roi.x1; x < roi.x2; ++x, ++d) {
        const double cx = x + 0.5, cy = y + 0.5;
        float lit = 1.0f - s.at(cx, cy);
        for (int k = 1; k <= reps; ++k) lit *= 1.0f - weight[size_t(k)] * s.at(cx - k * ux, cy - k * uy);
        *d = 1.0f - lit;
      }
    }
  });
  return Status::ok();
}

}  // namespace celfx::shadow
