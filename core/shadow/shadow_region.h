// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a shadow can be (regions of definition) and what part of the caster
// a display region reads (regions of interest). Both are exact up to a
// pixel of margin, not sampled: for one receiving plane and one light the
// display points whose crossing point Q lands in a rectangle form a convex
// polygon (crossing_map.h), clipped here in closed form.

#include <vector>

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

/// The limit of shadow_region: `display_window` scaled by `limit_scale`
/// about its centre (a non-finite or non-positive scale: 1).
Roi shadow_region_limit(const Roi& display_window, double limit_scale = 2.0);

/// How the scene of shadow_region_bound may differ from its `lowest` scene
/// in the frames a bound covers (ShadowCaster's region actions, where the
/// alpha, so the ground level and the median point, is not known).
struct SceneMotion {
  /// The ground rises by any amount in [0, level_range] pixels, and every
  /// point light with it (ShadowCaster's light stands on the ground line).
  double level_range = 0;
  /// The point lights marked in `follows_anchor` (one flag per scene light;
  /// missing: false) move right by any amount in [0, anchor_range] pixels
  /// (overhead virtual lights following the median point).
  double anchor_range = 0;
  std::vector<bool> follows_anchor;
  /// The lights in `follows_anchor` also rise by any amount in
  /// [0, anchor_lift_range] pixels, instead of with the ground (overhead
  /// virtual lights stand above the character's top).
  double anchor_lift_range = 0;
};

/// A region holding shadow_region(s, c, display_window, limit_scale) for
/// every scene s that `lowest` becomes under `motion` and every caster box
/// c inside caster_bounds. Exact for no motion (equal to shadow_region).
///
/// Why it holds (per receiving plane and light; the union is over both):
///  - Ground. Raising the ground and the point lights by D is a translation
///    T of the whole scene but the camera and the caster; so is moving a
///    light right with the caster where the ground is invariant under x moves
///    (its normal has no x component). The shadow of caster point C in the
///    moved scene is T applied to the shadow of T^-1 C in `lowest`, and
///    T^-1 C lies in caster_bounds extended down by level_range (left by
///    anchor_range). A 3D point moved by v parallel to the display is seen
///    at p + shift(p) v (CrossingMap::shift, > 0 and affine in p), so the
///    moved shadow is {p + shift(p) v} over the extended shadow's polygon:
///    its extremes are at the polygon's vertices and the ends of v's range.
///    The polygon is taken over every p that can land in the limit.
///    A light that follows the anchor over a ground not invariant under x
///    moves (rotated), or rises apart from the ground (anchor_lift_range):
///    the whole limit (always holds the shadow).
///  - Object plane (z = depth). A point light moved by v parallel to the
///    plane moves the shadow of each caster point by (depth / L.z) v
///    (central projection from the fixed caster point onto a parallel
///    plane), seen moved by shift * that (constant on the plane).
///    Directional lights do not move.
/// Empty when nothing casts.
Roi shadow_region_bound(const Scene& lowest, const SceneMotion& motion, const Roi& caster_bounds,
                        const Roi& display_window, double limit_scale = 2.0);

/// The part of `caster_bounds` that shadow_on_plane reads to render the
/// display region `window` (within a pixel, for the bilinear taps): for each
/// receiving plane and light, the image of the window's visible, lit part
/// through Q. Where that image is unbounded (Q at infinity) it is the whole
/// caster_bounds, which is always a correct, if larger, answer. Empty when
/// nothing is read.
Roi caster_region_needed(const Scene& scene, const Roi& window, const Roi& caster_bounds);

}  // namespace celfx::shadow
