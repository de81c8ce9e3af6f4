// SPDX-License-Identifier: Apache-2.0
#pragma once
// Porter-Duff compositing of premultiplied RGBA. Rules: see algo.h.

#include "core/image/image.h"
#include "core/status.h"

namespace celfx {

/// dst = fg over bg (premultiplied): dst = fg + (1 - fg.A) * bg.
/// Exceptions to the rules: all three images have 4 channels (RGBA); dst
/// may alias fg or bg.
Status over(ImageView dst, ConstImageView fg, ConstImageView bg, Roi roi = {}, int nthreads = 0);

/// One pixel of it in place: `dst` = `fg` over `dst`, `fg` premultiplied
/// RGBA, `dst` RGBA (4 channels) or a matte (1: its alpha alone). For
/// callers that composite layers pixel by pixel (HairInbetween's locks in
/// stacking order). Not a Status function: the caller checks the counts.
inline void over_pixel(float* dst, const float* fg, int dst_channels) {
  const float k = 1.0f - fg[3];
  if (dst_channels == 4)
    for (int c = 0; c < 4; ++c) dst[c] = fg[c] + dst[c] * k;
  else
    dst[0] = fg[3] + dst[0] * k;
}

/// dst = src * factor per pixel, where factor is channel `factor_channel`
/// of `factor` (e.g. a background multiplied by 1 - shadow.A). Exceptions:
/// `factor` may have any channel count; outside its bounds it reads as
/// `outside`; dst may alias src.
Status multiply_by_channel(ImageView dst, ConstImageView src, ConstImageView factor, int factor_channel,
                           float outside = 0.0f, Roi roi = {}, int nthreads = 0);

}  // namespace celfx
