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

/// dst = src * factor per pixel, where factor is channel `factor_channel`
/// of `factor` (e.g. a background multiplied by 1 - shadow.A). Exceptions:
/// `factor` may have any channel count; outside its bounds it reads as
/// `outside`; dst may alias src.
Status multiply_by_channel(ImageView dst, ConstImageView src, ConstImageView factor, int factor_channel,
                           float outside = 0.0f, Roi roi = {}, int nthreads = 0);

}  // namespace celfx
