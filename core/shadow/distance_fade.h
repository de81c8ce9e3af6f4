// SPDX-License-Identifier: Apache-2.0
#pragma once
// Fade along the shadow (beyond the thesis; GroundShadow2_S's range and tip
// fade): full strength near the contact, weaker towards the shadow's tip.
// Rules: see shadow.h.

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::shadow {

/// The factor at distance d from the contact: 1 up to range_start, then
/// linear to 1 - tip_fade at range_end, and 1 - tip_fade beyond (a step at
/// range_start when range_end <= range_start). tip_fade is clamped to
/// [0, 1]; a non-finite d gives 1 - tip_fade.
double distance_fade_factor(double d, double range_start, double range_end, double tip_fade);

/// dst = shadow * distance_fade_factor(distance), with the distance from
/// the contact read from channel `distance_channel` of `distance` (channel
/// 0 of shadow_on_plane's distances: |PQ|).
/// Exceptions to the rules: dst and shadow have 1 channel, `distance` any
/// (outside its bounds the distance reads 0, full strength); dst may alias
/// shadow; range_start, range_end and tip_fade must be finite (BadParam).
Status distance_fade(ImageView dst, ConstImageView shadow, ConstImageView distance, int distance_channel,
                     double range_start, double range_end, double tip_fade, Roi roi = {}, int nthreads = 0);

}  // namespace celfx::shadow
