// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gaussian blur of a matte (eq. 4.4's simplification and blur) whose cost
// falls rather than grows with sigma. Rules: see shadow.h.
//
// Below kResampleSigma it is gaussian_blur (core/algo/blur.h). From there
// on the matte is averaged over f x f blocks (f = floor(sigma / 4)),
// blurred at that resolution by gaussian_blur with sigma_l, and read back
// bilinearly; sigma_l makes the three variances add up to sigma^2 exactly:
//   (f^2 - 1) / 12 (block mean) + (f sigma_l)^2 + f^2 / 6 (bilinear tent).
// sigma_l stays near 4, so the low-resolution blur costs about 1/f^2 of a
// full one and the whole costs about two passes over the region. The
// result differs from gaussian_blur's by well under 1% of the matte's range
// (the tests bound it), invisible in a shadow this soft.

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::shadow {

constexpr double kResampleSigma = 8.0;

/// Blurs channel 0 of `src` (1 channel, 0 outside its bounds) by sigma
/// into dst (1 channel) over roi. The block grid is aligned on multiples of
/// f in the canonical frame, so tiles agree. Exceptions to the rules: sigma
/// finite and in [0, 2000] (BadParam); as for gaussian_blur, a region gives
/// the whole frame's pixels bitwise when it starts at or before the first
/// non-zero column and row of src (else to float rounding).
Status matte_blur(ImageView dst, ConstImageView src, double sigma, Roi roi = {}, int nthreads = 0);

/// Whether matte_blur's pixels over a region depend, to float rounding, on
/// where the region starts: from sigma 3, where gaussian_blur's box
/// cascade (running sums) takes over from its sampled kernel, the resampled
/// path included. False: any region gives the whole frame's pixels bitwise.
bool matte_blur_runs_from_start(double sigma);

/// How far from a pixel matte_blur reads src (and so how far a matte
/// spreads): grow regions by this.
int matte_blur_support(double sigma);

}  // namespace celfx::shadow
