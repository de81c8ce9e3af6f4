// SPDX-License-Identifier: Apache-2.0
#pragma once
// Contact-hardening softness (beyond the thesis, in the manner of
// percentage-closer soft shadows): a light of size s casts a penumbra
// s |PQ| / |QL| wide, so the shadow is sharp where it touches the feet
// (|PQ| = 0) and softer away from them. Rules: see shadow.h.

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::shadow {

/// Gaussian sigma matching a disk light's penumbra of width w: the disk's
/// 10%-90% ramp spans 0.687 w, a Gaussian's 2.563 sigma.
constexpr double kSigmaPerPenumbraWidth = 0.2680535;

/// The number of blur levels contact_hardening_blur interpolates between.
constexpr int kContactHardeningLevels = 6;

/// dst = the shadow blurred per pixel with sigma(p) = sqrt(base_sigma^2 +
/// c(p)^2), c(p) = min(max_sigma, kSigmaPerPenumbraWidth * light_size *
/// ratio(p)), ratio(p) = channel `penumbra_channel` of `penumbra` (channel 1
/// of shadow_on_plane's distances, |PQ| / |QL|; 0 outside its bounds).
/// Cost is bounded whatever the sigmas: the shadow is blurred with
/// matte_blur (cost falling with sigma) at kContactHardeningLevels fixed
/// levels c = 0, max_sigma / 16, / 8, / 4, / 2, max_sigma (each combined
/// with base_sigma as above), only those that some pixel of roi needs, and
/// each pixel interpolates linearly in c between its two levels.
/// light_size 0 (or max_sigma 0) is a uniform blur of base_sigma.
/// Exceptions to the rules: dst and shadow have 1 channel, penumbra any;
/// sigmas and light_size finite and >= 0, max_sigma <= 2000 (BadParam); as
/// for matte_blur, a region gives the whole frame's pixels bitwise when
/// it starts at or before the first non-zero column and row of the shadow
/// (else to float rounding).
Status contact_hardening_blur(ImageView dst, ConstImageView shadow, ConstImageView penumbra, int penumbra_channel,
                              double light_size, double base_sigma, double max_sigma, Roi roi = {},
                              int nthreads = 0);

}  // namespace celfx::shadow
