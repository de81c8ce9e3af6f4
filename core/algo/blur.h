// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gaussian blur whose cost does not grow with sigma. Rules: see algo.h.

#include "core/image/image.h"
#include "core/status.h"

namespace celfx {

/// Blurs `src` with a Gaussian of standard deviation sigma_x / sigma_y pixels
/// (eq. 4.4's G_sigma, used for the shadow's simplification and blur).
/// A sigma of 0 leaves that axis unfiltered.
///
/// For sigma >= 3 a cascade of four extended box filters (Gwosdek et al.
/// 2011) with exactly the variance sigma^2 gives O(1) cost per pixel whatever
/// sigma is, and a finite support, so a region renders the same pixels as the
/// whole frame; below that a sampled, normalised kernel of radius
/// ceil(3 sigma).
/// Exceptions to the rules: dst may have fewer bounds than needed by roi only
/// if roi is inside dst (checked); sigma must be finite and in [0, 2000].
Status gaussian_blur(ImageView dst, ConstImageView src, float sigma_x, float sigma_y, Roi roi = {},
                     int nthreads = 0);

/// How far from a pixel gaussian_blur reads its source: grow a region of
/// interest by this many pixels along the axis of `sigma`.
int gaussian_blur_support(float sigma);

}  // namespace celfx
