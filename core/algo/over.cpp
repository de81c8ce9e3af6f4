// SPDX-License-Identifier: Apache-2.0
#include "core/algo/over.h"

#include <string>

#include "core/algo/parallel.h"

namespace celfx {

Status over(ImageView dst, ConstImageView fg, ConstImageView bg, Roi roi, int nthreads) {
  if (!dst.valid()) return Status::bad_input("over: invalid destination image");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("over: roi outside the destination image");
  if (dst.nchannels() != 4 || (fg.valid() && fg.nchannels() != 4) || (bg.valid() && bg.nchannels() != 4))
    return Status::bad_input("over: images must be RGBA (4 channels)");
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = roi.x1; x < roi.x2; ++x) {
        const float* f = fg.valid() ? fg.pixel_checked(x, y) : nullptr;
        const float* b = bg.valid() ? bg.pixel_checked(x, y) : nullptr;
        float* d = dst.pixel(x, y);
        // Through a copy of bg's pixel: dst may alias fg or bg.
        float p[4] = {0, 0, 0, 0};
        if (b)
          for (int c = 0; c < 4; ++c) p[c] = b[c];
        if (f) over_pixel(p, f, 4);
        for (int c = 0; c < 4; ++c) d[c] = p[c];
      }
  });
  return Status::ok();
}

Status multiply_by_channel(ImageView dst, ConstImageView src, ConstImageView factor, int factor_channel,
                           float outside, Roi roi, int nthreads) {
  if (!dst.valid()) return Status::bad_input("multiply_by_channel: invalid destination image");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("multiply_by_channel: roi outside the destination");
  if (src.valid() && src.nchannels() != dst.nchannels())
    return Status::bad_input("multiply_by_channel: channel counts differ");
  if (factor.valid() && (factor_channel < 0 || factor_channel >= factor.nchannels()))
    return Status::bad_input("multiply_by_channel: factor channel " + std::to_string(factor_channel) +
                             " out of range");
  const int nch = dst.nchannels();
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = roi.x1; x < roi.x2; ++x) {
        const float* s = src.valid() ? src.pixel_checked(x, y) : nullptr;
        const float* f = factor.valid() ? factor.pixel_checked(x, y) : nullptr;
        const float k = f ? f[factor_channel] : outside;
        float* d = dst.pixel(x, y);
        for (int c = 0; c < nch; ++c) d[c] = s ? s[c] * k : 0.0f;
      }
  });
  return Status::ok();
}

}  // namespace celfx
