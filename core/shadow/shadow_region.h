// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a shadow can be (regions of definition) and what part of the caster
// a display region reads (regions of interest). Both are exact up to a
// pixel of margin, not sampled: for one receiving plane and one light the
// display points whose crossing point Q lands in a rectangle form a convex
// polygon (crossing_map.h), clipped here in closed form.

#include "core/image/roi.h"
#include "core/shadow/scene.h"

namespace celfx::shadow {

/// A region of the display holding every pixel where shadow_on_plane can be
/// non-zero for a caster whose alpha is 0 outside `caster_bounds`: for each
/// receiving plane and light, the display pixels whose Q lies within a pixel
/// of caster_bounds (the bilinear reach), and for an object plane only those
/// inside its matte's bounds; their union. Clipped to the display window
/// scaled by `limit_scale` about its centre (2: twice its width and height,
/// four times its area), so that a light near the horizon, whose shadow
/// runs to infinity, does not ask for a huge region; shadow beyond it is
/// dropped by the pipeline (shadow_caster.h) for every render alike.
/// Empty when nothing casts. A pinhole distance of 0 is taken from
/// caster_bounds' height (pass a camera from camera_for_display to avoid it).
Roi shadow_region(const Scene& scene, const Roi& caster_bounds, const Roi& display_window,
                  double limit_scale = 2.0);

/// The part of `caster_bounds` that shadow_on_plane reads to render the
/// display region `window` (within a pixel, for the bilinear taps): for each
/// receiving plane and light, the image of the window's visible, lit part
/// through Q. Where that image is unbounded (Q at infinity) it is the whole
/// caster_bounds, which is always a correct, if larger, answer. Empty when
/// nothing is read.
Roi caster_region_needed(const Scene& scene, const Roi& window, const Roi& caster_bounds);

}  // namespace celfx::shadow
