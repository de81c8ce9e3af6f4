// SPDX-License-Identifier: Apache-2.0
#pragma once
// Image lag (thesis §4.2.34, eq. 4.6 "Lp * Ps * T"): a non-uniform blur that
// drags the shadow along a direction by shifting copies of it.
// Rules: see shadow.h.

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::shadow {

/// dst = 1 - prod_{k=0..T} (1 - fade^k s(p - k step u)): the union of T + 1
/// copies of the matte `shadow`, copy k shifted by k * step pixels along the
/// unit direction u = (dir_x, dir_y) / |(dir_x, dir_y)| (Lp, Ps and T of eq.
/// 4.6; read bilinearly, so fractional steps such as the thesis' 1.5 are
/// smooth) and weighted fade^k. Copy 0 is the shadow itself, so a matte of
/// 1 stays 1; the shadow reaches step * T further along u, fading.
/// T = repetitions. With T = 0, step = 0 or a zero direction dst is the
/// shadow (clamped to [0, 1]).
/// Exceptions to the rules: dst and shadow have 1 channel; step and the
/// direction are finite, repetitions in [0, 1000], fade in [0, 1]
/// (BadParam otherwise).
Status image_lag(ImageView dst, ConstImageView shadow, double dir_x, double dir_y, double step, int repetitions,
                 double fade, Roi roi = {}, int nthreads = 0);

/// The region of `shadow` that image_lag reads to write `roi` (the roi and
/// its copy moved back by step * T along u, and a pixel for the taps).
Roi image_lag_source_region(const Roi& roi, double dir_x, double dir_y, double step, int repetitions);

/// The region image_lag's result can be non-zero in for a shadow that is 0
/// outside `shadow_bounds` (moved forward by step * T, and a pixel).
Roi image_lag_extent(const Roi& shadow_bounds, double dir_x, double dir_y, double step, int repetitions);

}  // namespace celfx::shadow
