// SPDX-License-Identifier: Apache-2.0
#pragma once
// A small analytic reference of the shadow model of core/shadow/scene.h,
// written from scene.h's text alone (independent of the GPU path's code):
// per display pixel the eye ray, its hit on the receiving plane, the segment
// to each light, the bilinear alpha where it crosses the billboard; the mean
// over the lights. The GPU path is checked against it and against the CPU
// path (shadow_on_plane): two independent statements of one model.

#include "core/image/image.h"
#include "core/shadow/scene.h"

namespace celfx::shadow::testing {

/// One-channel shadow matte over `roi`, caster alpha = last channel.
Image reference_shadow(ConstImageView caster, const Scene& scene, const Roi& roi);

/// Bilinear sample of channel c with pixel (x, y) at (x + 0.5, y + 0.5), 0 outside.
double bilinear(ConstImageView img, int c, double x, double y);

}  // namespace celfx::shadow::testing
